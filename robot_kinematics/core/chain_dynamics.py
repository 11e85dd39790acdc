# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
r"""
The paper's six torque terms for any serial chain with inertials (SPEC 4).

Units: rad, rad/s, rad/s^2, kg, m, kg m^2, N m. With ``M(q)`` the joint-space
inertia matrix, ``Gamma`` its Christoffel symbols, ``g(q)`` gravity and ``J``
the rotor inertias reflected to the joints, joint i's torque is

.. math::

    \tau_i = M_{ii} \ddot q_i + \sum_{j \ne i} M_{ij} \ddot q_j + J_i \ddot q_i
           + \sum_j \Gamma_{ijj} \dot q_j^2 + \sum_{j \ne k} \Gamma_{ijk} \dot q_j \dot q_k
           + g_i

(effective, coupling and actuator inertia, centripetal, Coriolis, gravity).
Every part comes from recursive Newton-Euler passes (``rnea``) over a batch
of cases: ``g = rnea(q, 0, 0)``; ``M qdd = rnea(q, 0, qdd) - g`` (these static
cases skip every velocity term), its diagonal from the composite inertia
beyond each joint; the centripetal part is ``sum_j rnea(q, qd_j e_j, 0)``
without gravity; the Coriolis part is ``rnea(q, qd, 0)`` without gravity less
the centripetal part. Vectorised over samples and cases at once; the joint
frames are made once a sample.

Body ``i`` is the child link of joint ``i`` with everything fixed to it: links
on fixed joints, and links beyond joints off the chain, held at zero, ride on
it as payload (so do bodies beyond the tip, on the last body).
"""

from dataclasses import dataclass
from functools import cached_property
import math

import numpy as np
import numpy.typing as npt

from robot_kinematics.core.chain import rotations_about, SerialChain
from robot_kinematics.core.dynamics import joint_torque_terms, state_torque_terms, TERM_NAMES
from robot_kinematics.core.dynamics import TorqueTerms
from robot_kinematics.core.models import ThreeLinkArm
from robot_kinematics.core.subproblems import cross, cross_matrix
from robot_kinematics.core.validation import rows

BLOCK_SIZE = 4096
"""Samples per block (each carries n + 3 Newton-Euler cases, in two passes)."""


@dataclass(frozen=True)
class ChainInertia:
    """
    A chain with the inertia of each body, its rotors and gravity.

    Attributes
    ----------
    chain : SerialChain
    masses : tuple of float
        Mass of body i (the child link of joint i and its payload), kg.
    centres : tuple of tuple
        Its centre of mass in joint i's frame, m.
    inertias : tuple of tuple
        Its rotational inertia about the centre of mass, joint i's frame axes,
        row-major 3x3, kg m^2.
    rotor_inertias : tuple of float
        Rotor inertia reflected to joint i (times the gear ratio squared), kg m^2.
    gravity : tuple of float
        Gravity in the base frame, m/s^2.

    """

    chain: SerialChain
    masses: tuple[float, ...]
    centres: tuple[tuple[float, float, float], ...]
    inertias: tuple[tuple[float, ...], ...]
    rotor_inertias: tuple[float, ...]
    gravity: tuple[float, float, float] = (0.0, 0.0, -9.80665)

    def __post_init__(self):
        n = self.chain.n_joints
        if not (len(self.masses) == len(self.centres) == len(self.inertias)
                == len(self.rotor_inertias) == n):
            raise ValueError(f'a chain of {n} joints needs {n} bodies and rotor inertias')
        if not all(math.isfinite(m) and m >= 0.0 for m in self.masses):
            raise ValueError(f'masses must be finite and >= 0 kg, got {self.masses}')

    @property
    def joint_names(self) -> tuple[str, ...]:
        """Name the chain's joints, in chain order."""
        return self.chain.joint_names

    @cached_property
    def arrays(self) -> 'BodyArrays':
        """Give the constants of the Newton-Euler pass as arrays, made once."""
        origins = self.chain.origin_matrices
        axes = np.array(self.chain.axes)
        return BodyArrays(axes, origins[:, :3, :3], cross_matrix(origins[:, :3, 3]),
                          cross_matrix(self.centres), cross_matrix(axes), np.array(self.masses),
                          np.swapaxes(np.array(self.inertias).reshape(-1, 3, 3), -1, -2),
                          np.array(self.gravity))


@dataclass(frozen=True)
class BodyArrays:
    """
    A :class:`ChainInertia` as the arrays its Newton-Euler pass multiplies.

    ``by_*`` are cross-product matrices (``a x v = a [v]_x``, row vectors) of
    each origin's offset, body centre and axis; ``inertias_t`` are transposed.
    Shapes (n, 3), (n, 3, 3) and, for ``masses``, (n,); ``gravity`` (3,).
    """

    axes: np.ndarray
    links: np.ndarray
    by_offset: np.ndarray
    by_centre: np.ndarray
    by_axis: np.ndarray
    masses: np.ndarray
    inertias_t: np.ndarray
    gravity: np.ndarray


def _rnea(model: ChainInertia, rotations, qd=None, qdd=None, gravity=None):
    """
    Inverse dynamics of C cases of S samples: torques (C, S, n).

    ``rotations`` (S, n, 3, 3) are each joint's frame in the one before at the
    samples' ``q`` (:func:`_joint_frames`); ``qd`` and ``qdd`` (C, S, n) or None
    for zero, ``gravity`` (C,) flags the cases that feel it (None: none do).
    The bodies' velocities and accelerations run outwards in each body's frame,
    the forces back inwards; joint i's torque is its axis' share of the moment.
    Without ``qd`` every velocity term is left out, not computed as zero. A
    cross product with a constant vector ``c`` is the product with its matrix,
    ``a x c = a [c]_x`` (row vectors).
    """
    bodies = model.arrays
    n = model.chain.n_joints
    cases = len(next(x for x in (qd, qdd, gravity) if x is not None))
    shape = (cases, rotations.shape[0], 3)
    axes, offsets, by_centre = bodies.axes, bodies.by_offset, bodies.by_centre
    omega, alpha = np.zeros(shape), np.zeros(shape)
    linear = (np.zeros(shape) if gravity is None
              else np.broadcast_to(np.where(gravity[:, None, None], -bodies.gravity, 0.0), shape))
    forces, moments = [], []
    for i in range(n):
        into = rotations[:, i]  # frame i in the base-ward frame: its transpose takes vectors in
        step = linear + alpha @ offsets[i]
        if qd is not None:
            step = step + cross(omega, omega @ offsets[i])
        linear = np.einsum('sba,csb->csa', into, step)
        alpha = np.einsum('sba,csb->csa', into, alpha)
        if qd is not None:
            omega = np.einsum('sba,csb->csa', into, omega)
            alpha = alpha + (omega @ bodies.by_axis[i]) * qd[..., i, None]
            omega = omega + axes[i] * qd[..., i, None]
        if qdd is not None:
            alpha = alpha + axes[i] * qdd[..., i, None]
        centre_acceleration = linear + alpha @ by_centre[i]
        moment = alpha @ bodies.inertias_t[i]
        if qd is not None:
            centre_acceleration = centre_acceleration + cross(omega, omega @ by_centre[i])
            moment = moment + cross(omega, omega @ bodies.inertias_t[i])
        forces.append(bodies.masses[i] * centre_acceleration)
        moments.append(moment)
    torque = np.empty(shape[:2] + (n,))
    force, moment = np.zeros(shape), np.zeros(shape)
    for i in reversed(range(n)):
        if i + 1 < n:
            outward = rotations[:, i + 1]
            force = np.einsum('sab,csb->csa', outward, force)
            moment = np.einsum('sab,csb->csa', outward, moment) - force @ offsets[i + 1]
        moment = moment + moments[i] - forces[i] @ by_centre[i]
        force = force + forces[i]
        torque[..., i] = moment @ axes[i]
    return torque


def _joint_frames(model: ChainInertia, q: np.ndarray) -> np.ndarray:
    """Each joint's frame in the one before, ``origin_i R(a_i, q_i)``: (S, n, 3, 3) of (S, n)."""
    bodies = model.arrays
    return np.einsum('iab,kibc->kiac', bodies.links, rotations_about(bodies.axes, q))


def chain_torque_terms(model: ChainInertia, q: npt.ArrayLike, qd: npt.ArrayLike,
                       qdd: npt.ArrayLike) -> TorqueTerms:
    """
    Split the joint torques of samples into the six terms of the module docstring.

    Parameters
    ----------
    model : ChainInertia
        The chain and its bodies (``urdf_chain.chain_inertia_from_urdf``).
    q, qd, qdd : array_like, shape (N, n)
        Joint angles, rates and accelerations: rad, rad/s, rad/s^2.

    Returns
    -------
    TorqueTerms
        Each term (N, n), N m; ``total`` is inverse dynamics plus ``J qdd``.

    """
    n = model.chain.n_joints
    q, qd, qdd = (rows(values, name, n) for values, name in ((q, 'q'), (qd, 'qd'),
                                                             (qdd, 'qdd')))
    if not len(q) == len(qd) == len(qdd):
        raise ValueError(f'q, qd and qdd must hold as many samples, got {len(q)}, {len(qd)} '
                         f'and {len(qdd)}')
    parts = [_terms_block(model, q[s:s + BLOCK_SIZE], qd[s:s + BLOCK_SIZE],
                          qdd[s:s + BLOCK_SIZE]) for s in range(0, len(q), BLOCK_SIZE)]
    return TorqueTerms(*(np.concatenate(arrays) for arrays in zip(*parts)))


def _terms_block(model, q, qd, qdd):
    """
    Split samples (S, n) into the six terms.

    Moving cases (no acceleration, no gravity): ``qd_j e_j`` each, whose sum
    is the centripetal part, and ``qd``, the whole velocity product. Static
    cases (no velocity): gravity ``g`` and ``g + M qdd``, with the diagonal of
    ``M`` from the composite inertias (:func:`_inertia_diagonal`), in a pass
    that leaves out every velocity term. Below :data:`ONE_PASS_BELOW` samples,
    where NumPy calls cost more than arithmetic, one pass takes gravity, the n
    columns of ``M`` (unit accelerations) and the moving cases together.
    """
    samples, n = q.shape
    eye = np.eye(n)
    frames = _joint_frames(model, q)
    rates = np.empty((n + 1, samples, n))
    rates[:n] = eye[:, None, :] * qd[None]
    rates[n] = qd
    if samples < ONE_PASS_BELOW:
        units = np.broadcast_to(eye[:, None, :], (n, samples, n))
        still = np.zeros((n + 1, samples, n))
        torque = _rnea(model, frames, qd=np.concatenate([still, rates]),
                       qdd=np.concatenate([still[:1], units, still]),
                       gravity=np.arange(2 * n + 2) == 0)
        gravity, moving = torque[0], torque[n + 1:]
        mass = np.moveaxis(torque[1:n + 1], 0, -1)  # (S, n, n), column j from case 1 + j
        effective = np.einsum('kii->ki', mass) * qdd
        coupling = np.einsum('kij,kj->ki', mass, qdd) - effective
    else:
        gravity, loaded = _rnea(model, frames, qdd=np.stack([np.zeros_like(qdd), qdd]),
                                gravity=np.ones(2, dtype=bool))
        moving = _rnea(model, frames, qd=rates)
        effective = _inertia_diagonal(model, frames) * qdd
        coupling = loaded - gravity - effective
    actuator = np.array(model.rotor_inertias) * qdd
    centripetal = moving[:n].sum(axis=0)
    coriolis = moving[n] - centripetal
    return effective, coupling, actuator, centripetal, coriolis, gravity


ONE_PASS_BELOW = 32
"""Samples below which one Newton-Euler pass takes every case, the columns of ``M`` among them."""


def _inertia_diagonal(model: ChainInertia, frames: np.ndarray) -> np.ndarray:
    r"""
    Find ``M_ii`` (S, n): the inertia of bodies i..n, rigid, about joint i's axis.

    .. math:: M_{ii} = a_i^T J_i a_i, \quad
              J_i = \sum_{k \ge i} I_k + m_k (|r_k|^2 \mathbb{1} - r_k r_k^T)

    with ``r_k`` body k's centre from joint i's origin, in frame i. Inwards from
    the tip, the bodies beyond i keep their mass ``m``, first moment ``h`` and
    ``J`` about the next origin; moved by ``R`` and ``p`` (that origin in frame
    i), with ``g = R h``: ``h -> m p + g`` and ``J -> R J R^T + m (|p|^2 1 - p p^T)
    + 2 (p . g) 1 - p g^T - g p^T``.
    """
    bodies = model.arrays
    n, samples = model.chain.n_joints, frames.shape[0]
    offsets = model.chain.origin_matrices[:, :3, 3]
    centres = np.array(model.centres)
    eye = np.eye(3)
    own = [bodies.inertias_t[i].T + bodies.masses[i] * (
        centres[i] @ centres[i] * eye - np.outer(centres[i], centres[i])) for i in range(n)]
    diagonal = np.empty((samples, n))
    mass, moment, inertia = 0.0, np.zeros((samples, 3)), np.zeros((samples, 3, 3))
    for i in reversed(range(n)):
        if i + 1 < n:
            turn, p = frames[:, i + 1], offsets[i + 1]
            g = np.einsum('sab,sb->sa', turn, moment)
            inertia = (turn @ inertia @ np.swapaxes(turn, -1, -2)
                       + mass * (p @ p * eye - np.outer(p, p))
                       + 2.0 * (g @ p)[:, None, None] * eye
                       - p[:, None] * g[:, None, :] - g[:, :, None] * p)
            moment = mass * p + g
        mass = mass + bodies.masses[i]
        moment = moment + bodies.masses[i] * centres[i]
        inertia = inertia + own[i]
        diagonal[:, i] = np.einsum('a,sab,b->s', bodies.axes[i], inertia, bodies.axes[i])
    return diagonal


def torque_terms(model: ChainInertia | ThreeLinkArm, q, qd, qdd) -> TorqueTerms:
    """
    Split the torques of samples (N, n) of any arm: the 3-link arm's closed form, else RNEA.

    As :func:`chain_torque_terms`, and for a
    :class:`~robot_kinematics.core.models.ThreeLinkArm` as
    :func:`~robot_kinematics.core.dynamics.joint_torque_terms` (its closed form, faster).
    """
    if isinstance(model, ThreeLinkArm):
        return joint_torque_terms(model, q, qd, qdd)
    return chain_torque_terms(model, q, qd, qdd)


def state_terms(model: ChainInertia | ThreeLinkArm, q, qd, qdd) -> tuple[tuple[float, ...], ...]:
    """
    Split the torque of one state (n floats each) of any arm: the six terms, then the total.

    As :func:`~robot_kinematics.core.dynamics.state_torque_terms` (Python floats, for a live
    robot), which serves the 3-link arm; a chain takes one sample of :func:`chain_torque_terms`.
    """
    if isinstance(model, ThreeLinkArm):
        return state_torque_terms(model, q, qd, qdd)
    terms = chain_torque_terms(model, [q], [qd], [qdd])
    return tuple(tuple(getattr(terms, name)[0].tolist()) for name in TERM_NAMES) + (
        tuple(terms.total[0].tolist()),)


def chain_mass_matrix(model: ChainInertia, q: npt.ArrayLike) -> np.ndarray:
    """Find the joint-space inertia matrices ``M(q)`` (N, n, n), kg m^2 (rotors left out)."""
    n = model.chain.n_joints
    q = rows(q, 'q', n)
    accelerations = np.broadcast_to(np.eye(n)[:, None, :], (n, len(q), n))
    torque = _rnea(model, _joint_frames(model, q), qdd=accelerations)  # (n, S, n): column j
    return np.moveaxis(torque, 0, -1)
