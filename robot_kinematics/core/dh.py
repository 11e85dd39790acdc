# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""
Serial chains of revolute joints in standard Denavit-Hartenberg form.

Units: metres and radians. Each link transform follows R. P. Paul's
convention, the one the paper cites:

.. math::

    A_i = R_z(\\theta_i) \\, T_z(d_i) \\, T_x(a_i) \\, R_x(\\alpha_i)

and the tool pose is ``T_base_tool = A_1 ... A_n = [n o a p]``: its columns
are the tool's normal, orientation and approach vectors and its position,
all in the base frame.
"""

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from robot_kinematics.core.validation import batch, finite_array


@dataclass(frozen=True)
class DHChain:
    """
    An immutable DH table of revolute joints.

    Attributes
    ----------
    d, a : tuple of float
        Link offsets along ``z_{i-1}`` and lengths along ``x_i``, in metres.
    alpha : tuple of float
        Link twists about ``x_i``, in radians.
    joint_names : tuple of str
        One name per joint, in chain order.
    """

    d: tuple[float, ...]
    a: tuple[float, ...]
    alpha: tuple[float, ...]
    joint_names: tuple[str, ...]

    def __post_init__(self):
        n = len(self.joint_names)
        for field in ('d', 'a', 'alpha'):
            values = np.asarray(getattr(self, field), dtype=np.float64)
            if values.shape != (n,) or not np.isfinite(values).all():
                raise ValueError(f'DH {field} must hold {n} finite numbers, got {values}')
            object.__setattr__(self, field, tuple(float(v) for v in values))

    @property
    def n_joints(self) -> int:
        """Number of joints."""
        return len(self.joint_names)


def _twist(alpha: float) -> tuple[float, float]:
    """Return ``(cos alpha, sin alpha)``, exact for multiples of 90 degrees."""
    quarter_turns = alpha / (np.pi / 2)
    if abs(quarter_turns - round(quarter_turns)) < 1e-15:
        return [(1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -1.0)][round(quarter_turns) % 4]
    return float(np.cos(alpha)), float(np.sin(alpha))


def forward_kinematics(chain: DHChain, q: npt.ArrayLike) -> np.ndarray:
    """
    Tool pose ``T_base_tool`` of ``chain`` at joint angles ``q``.

    Parameters
    ----------
    chain : DHChain
    q : array_like, shape (..., n_joints)
        Joint angles in radians.

    Returns
    -------
    numpy.ndarray, shape (..., 4, 4)
        Homogeneous transforms from the tool frame to the base frame.
    """
    q_rad, lead = batch(finite_array(q, 'q', (chain.n_joints,)), 1)
    rotation, position = _compose(chain, q_rad.T)
    pose = np.zeros((q_rad.shape[0], 4, 4))
    pose[:, :3, :3] = np.moveaxis(rotation, (0, 1), (-2, -1))
    pose[:, :3, 3] = position.T
    pose[:, 3, 3] = 1.0
    return pose.reshape(lead + (4, 4))


def _compose(chain: DHChain, q_rad: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """
    Multiply the link transforms for joint angles ``q_rad`` of shape (n, M).

    Returns the rotation as an array ``R[row, column, sample]`` of shape
    (3, 3, M) and the position, shape (3, M). Works on column vectors so that
    each step is a handful of elementwise operations over the batch:
    ``R Rz(theta) Rx(alpha)`` rotates the x, y columns by theta and then the
    y, z columns by alpha; the origin moves by ``d z_{i-1} + a x_i``.
    """
    n_samples = q_rad.shape[1]
    x_axis = np.zeros((3, n_samples))
    y_axis = np.zeros((3, n_samples))
    z_axis = np.zeros((3, n_samples))
    x_axis[0] = y_axis[1] = z_axis[2] = 1.0
    position = np.zeros((3, n_samples))
    cos_q, sin_q = np.cos(q_rad), np.sin(q_rad)
    for i in range(chain.n_joints):
        c, s = cos_q[i], sin_q[i]
        x_new = c * x_axis + s * y_axis
        y_rot = c * y_axis - s * x_axis
        if chain.d[i]:
            position += chain.d[i] * z_axis
        if chain.a[i]:
            position += chain.a[i] * x_new
        cos_alpha, sin_alpha = _twist(chain.alpha[i])
        if (cos_alpha, sin_alpha) == (1.0, 0.0):
            y_axis = y_rot
        elif cos_alpha == 0.0:
            y_axis, z_axis = sin_alpha * z_axis, -sin_alpha * y_rot
        else:
            y_axis, z_axis = (cos_alpha * y_rot + sin_alpha * z_axis,
                              cos_alpha * z_axis - sin_alpha * y_rot)
        x_axis = x_new
    return np.stack([x_axis, y_axis, z_axis], axis=1), position
