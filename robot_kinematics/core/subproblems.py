# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
r"""
The Paden-Kahan subproblems the closed-form IK of any arm is built from, over batches.

Units: rad; vectors are arrays of shape (..., 3), axes unit. With
``R(k, theta) p = p_par + cos(theta) p_perp + sin(theta) k x p`` (Rodrigues):

- :func:`rotation_between` (subproblem 1): ``theta`` that turns ``p`` onto ``q``
  about ``k``, ``atan2(k . (p' x q'), p' . q')`` of their parts normal to ``k``;
- :func:`rotations_to_height` (subproblem 4): both ``theta`` with
  ``h . R(k, theta) p = d``, :math:`A \cos\theta + B \sin\theta = c`;
- :func:`rotations_to_distance` (subproblem 3): both ``theta`` with
  ``|R(k, theta) u - w| = delta``, subproblem 4 with ``h = w``.

Where no angle solves a problem exactly, the nearest is returned and flagged;
where every angle does (a free angle), 0 is returned and flagged. Elias and
Wen's IK-Geo (2024) and Ostermeier, Külz and Althoff's EAIK (2025) decompose
6R arms into the same subproblems.
"""

import numpy as np

DEGENERATE = 1e-12
"""Below this size (squared) a vector's part normal to an axis counts as zero: the angle is
flagged free."""

LOST = 1e-14
"""Below this, relative to ``|h| |p|`` (its largest value), subproblem 4's amplitude is
rounding: the angle is taken as 0."""


def _dot(a, b):
    """Take ``a . b`` over the last axis; with one fixed vector, one matrix product."""
    a, b = np.asarray(a), np.asarray(b)
    if a.ndim == 1:
        return b @ a
    if b.ndim == 1:
        return a @ b
    return np.einsum('...i,...i->...', a, b)


LEVI_CIVITA = np.zeros((3, 3, 3))
for _i, _j, _k in ((0, 1, 2), (1, 2, 0), (2, 0, 1)):
    LEVI_CIVITA[_i, _j, _k], LEVI_CIVITA[_i, _k, _j] = 1.0, -1.0
"""``epsilon_ijk``: ``(a x b)_i = epsilon_ijk a_j b_k``."""

FEW_VECTORS = 64
"""Up to this many vectors a cross product is one ``einsum`` with :data:`LEVI_CIVITA`
(one NumPy call); above, three components written in place (less arithmetic)."""


def cross_matrix(vectors) -> np.ndarray:
    """Give ``[v]_x`` (..., 3, 3) of vectors (..., 3): ``a [v]_x = a x v`` (row vectors ``a``)."""
    return np.einsum('kij,...j->...ik', LEVI_CIVITA, np.asarray(vectors, dtype=np.float64))


def cross(a, b, axis: int = -1) -> np.ndarray:
    """Take ``a x b`` over ``axis``, the last or the first (``numpy.cross`` costs 3x as much)."""
    a, b = np.asarray(a), np.asarray(b)
    if max(a.size, b.size) <= 3 * FEW_VECTORS:
        return np.einsum('ijk,...j,...k->...i' if axis == -1 else 'ijk,j...,k...->i...',
                         LEVI_CIVITA, a, b)
    product = np.empty(np.broadcast_shapes(a.shape, b.shape))
    a, b, components = (np.moveaxis(x, axis, 0) for x in (a, b, product))
    for i, (j, k) in enumerate(((1, 2), (2, 0), (0, 1))):
        np.subtract(a[j] * b[k], a[k] * b[j], out=components[i])
    return product


def rotation_between(k, p, q) -> tuple[np.ndarray, np.ndarray]:
    """
    Subproblem 1: the rotation about ``k`` that takes ``p`` nearest ``q``.

    Returns ``(theta, free)``: ``free`` where ``p`` or ``q`` lies within
    ``sqrt(DEGENERATE)`` of ``k`` (near a continuum of angles; ``theta`` is
    still the one their parts normal to ``k`` give, 0 where those vanish).
    """
    p_perp = p - _dot(k, p)[..., None] * k
    q_perp = q - _dot(k, q)[..., None] * k
    sine, cosine = _dot(k, cross(p_perp, q_perp)), _dot(p_perp, q_perp)
    free = (_dot(p_perp, p_perp) < DEGENERATE) | (_dot(q_perp, q_perp) < DEGENERATE)
    return np.arctan2(sine, cosine), free


def rotations_to_height(h, k, p, d, sine=None):
    r"""
    Subproblem 4: both ``theta`` with ``h . R(k, theta) p = d``.

    .. math:: A \cos\theta + B \sin\theta = c, \quad A = h \cdot p_\perp,
              B = h \cdot (k \times p), \quad c = d - (h \cdot k)(k \cdot p)

    so ``theta = atan2(B, A) +- acos(c / sqrt(A^2 + B^2))``. Returns
    ``(theta_plus, theta_minus, missed, free, double)``: ``missed`` where
    ``|c|`` exceeds the amplitude (the nearest angle is returned twice, and
    ``missed`` holds by how much), ``free`` where the amplitude is zero, and
    ``double`` where the two roots meet (within ``DEGENERATE`` of a tangency).
    Near a tangency ``acos`` keeps only half the digits; a caller that knows
    ``sqrt(A^2 + B^2 - c^2)`` in another way passes it as ``sine`` and gets
    ``atan2(sine, c)`` instead.
    """
    p_perp = p - _dot(k, p)[..., None] * k
    a, b = _dot(h, p_perp), _dot(h, cross(k, p))
    c = d - _dot(h, k) * _dot(k, p)
    amplitude = np.hypot(a, b)
    free = amplitude * amplitude < DEGENERATE
    # Near a free angle the roots are still defined (a shoulder 1e-7 m off its singular set):
    # only an amplitude lost in rounding leaves them to the 0 of a free angle.
    lost = amplitude <= LOST * np.sqrt(_dot(h, h) * _dot(p, p))
    ratio = np.where(lost, 0.0, c / np.where(lost, 1.0, amplitude))
    missed = np.where(lost, np.abs(c), np.maximum(np.abs(c) - amplitude, 0.0))
    offset = (np.arccos(np.clip(ratio, -1.0, 1.0)) if sine is None
              else np.arctan2(sine, np.where(lost, 1.0, c)))
    centre = np.where(lost, 0.0, np.arctan2(b, a))
    double = ~free & (np.abs(np.abs(ratio) - 1.0) < np.sqrt(DEGENERATE))
    return centre + offset, centre - offset, missed, free, double


def rotations_to_distance(k, u, w, delta):
    """
    Subproblem 3: both ``theta`` with ``|R(k, theta) u - w| = delta``.

    ``u`` and ``w`` are taken from one point of the axis. By the law of
    cosines this is ``w . R(k, theta) u = (|u|^2 + |w|^2 - delta^2) / 2``,
    solved by :func:`rotations_to_height` (same returns; ``missed`` in the
    units of that product, m^2).
    """
    d = 0.5 * (_dot(u, u) + _dot(w, w) - delta * delta)
    return rotations_to_height(w, k, u, d)
