# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
r"""
Any serial chain of revolute joints, as a URDF describes it, and its forward kinematics.

Units: m, rad. Joint ``i`` turns its frame about its unit ``axis`` (in that
frame) by ``q_i``; ``origin_i`` places joint ``i``'s frame in joint ``i - 1``'s
(the base link's for the first), fixed joints before it folded in, and
``tip`` places the tip link in the last joint's frame:

.. math::

    T_{base\_tip}(q) = O_1 R(a_1, q_1) O_2 R(a_2, q_2) \cdots O_n R(a_n, q_n) O_{tip}

At ``q = 0`` joint ``i``'s axis in the base frame is ``omega_i`` through the
point ``p_i`` (its frame's origin), and the tip is at ``home``; the chain is
then the product of exponentials ``T(q) = e^{xi_1 q_1} ... e^{xi_n q_n} home``
with ``e^{xi q} x = p + R(omega, q) (x - p)``, the form the IK works in.
"""

from dataclasses import dataclass
from functools import cached_property
import math

import numpy as np
import numpy.typing as npt

from robot_kinematics.core.validation import finite_array


def rotations_about(axes: np.ndarray, angles: np.ndarray) -> np.ndarray:
    r"""
    Rotation matrices about unit ``axes`` (..., 3) by ``angles`` (...), Rodrigues' formula.

    .. math:: R = \cos q \, I + \sin q \, [a]_\times + (1 - \cos q) \, a a^T
    """
    axes, angles = np.asarray(axes, dtype=np.float64), np.asarray(angles, dtype=np.float64)
    x, y, z = np.moveaxis(axes, -1, 0)
    s, c = np.sin(angles), np.cos(angles)
    v = 1.0 - c
    xs, ys, zs = x * s, y * s, z * s
    xv, yv = x * v, y * v
    xy, xz, yz = xv * y, xv * z, yv * z
    rows = ((c + xv * x, xy - zs, xz + ys),
            (xy + zs, c + yv * y, yz - xs),
            (xz - ys, yz + xs, c + z * z * v))
    return np.stack([np.stack(row, -1) for row in rows], -2)


@dataclass(frozen=True)
class SerialChain:
    """
    A serial chain of revolute joints from a base link to a tip link.

    Attributes
    ----------
    joint_names : tuple of str
        The movable joints, base to tip.
    origins : tuple of tuple
        Each joint's 4x4 ``origin_i``, row-major (16 floats).
    axes : tuple of tuple
        Each joint's unit axis in its own frame.
    tip : tuple of float
        The tip link in the last joint's frame, 4x4 row-major.
    velocity_limits : tuple of float
        Largest ``|qd|`` of each joint, rad/s (inf where none is given); empty
        when the chain has none.
    lower, upper : tuple of float
        Joint limits, rad; a continuous joint has infinite ones.
    base_link, tip_link : str
        The links the chain runs between.

    """

    joint_names: tuple[str, ...]
    origins: tuple[tuple[float, ...], ...]
    axes: tuple[tuple[float, float, float], ...]
    tip: tuple[float, ...]
    lower: tuple[float, ...]
    upper: tuple[float, ...]
    base_link: str = 'base_link'
    tip_link: str = 'tool0'
    velocity_limits: tuple[float, ...] = ()

    def __post_init__(self):
        n = len(self.joint_names)
        if not (len(self.origins) == len(self.axes) == len(self.lower) == len(self.upper) == n):
            raise ValueError('a chain needs one origin, axis and pair of limits per joint')
        if self.velocity_limits and not (len(self.velocity_limits) == n and all(
                v > 0.0 for v in self.velocity_limits)):
            raise ValueError(f'velocity_limits must be none or {n} rates > 0 rad/s (inf for '
                             f'none), got {self.velocity_limits}')
        for axis in self.axes:
            if abs(math.hypot(*axis) - 1.0) > 1e-9:
                raise ValueError(f'joint axes must be unit vectors, got {axis}')

    @property
    def n_joints(self) -> int:
        """Count the movable joints."""
        return len(self.joint_names)

    @cached_property
    def limited_joints(self) -> tuple[tuple[int, float, float], ...]:
        """``(index, lower, upper)`` of each joint with a finite limit."""
        return tuple((k, low, high) for k, (low, high) in enumerate(zip(self.lower, self.upper))
                     if low > -math.inf or high < math.inf)

    @cached_property
    def origin_matrices(self) -> np.ndarray:
        """``origin_i`` as an (n, 4, 4) array."""
        return np.array(self.origins, dtype=np.float64).reshape(-1, 4, 4)

    @cached_property
    def tip_matrix(self) -> np.ndarray:
        """``origin_tip`` as a 4x4 array."""
        return np.array(self.tip, dtype=np.float64).reshape(4, 4)

    @cached_property
    def screw_axes(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(omega, p, home)`` at ``q = 0``: axes (n, 3) and points (n, 3) in the base frame."""
        frame, omegas, points = np.eye(4), [], []
        for origin, axis in zip(self.origin_matrices, np.array(self.axes)):
            frame = frame @ origin
            omegas.append(frame[:3, :3] @ axis)
            points.append(frame[:3, 3].copy())
        return np.array(omegas), np.array(points), frame @ self.tip_matrix


def chain_forward_kinematics(chain: SerialChain, q: npt.ArrayLike) -> np.ndarray:
    """
    Tool poses ``T_base_tip`` of joint angles ``q``.

    Parameters
    ----------
    chain : SerialChain
        The chain, from :func:`~robot_kinematics.core.urdf_chain.chain_from_urdf`.
    q : array_like, shape (n,) or (..., n)
        Joint angles, rad.

    Returns
    -------
    numpy.ndarray, shape (4, 4) or (..., 4, 4)

    """
    q = finite_array(q, 'q', (chain.n_joints,))
    rotations = rotations_about(np.array(chain.axes), q)
    pose = np.broadcast_to(np.eye(4), q.shape[:-1] + (4, 4)).copy()
    joint = np.zeros(q.shape[:-1] + (4, 4))
    joint[..., 3, 3] = 1.0
    for k, origin in enumerate(chain.origin_matrices):
        joint[..., :3, :3] = rotations[..., k, :, :]
        pose = pose @ origin @ joint
    return pose @ chain.tip_matrix


def chain_jacobian(chain: SerialChain, q: npt.ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    r"""
    Tool poses and geometric Jacobians of joint angles ``q``, in the base frame.

    Column ``i`` is ``(z_i x (p_tip - o_i), z_i)``: the tip point's velocity
    (m/s) and the tool's angular velocity (rad/s) per unit rate of joint
    ``i``, with ``z_i`` its axis and ``o_i`` its frame's origin at ``q``.

    Returns
    -------
    tuple of numpy.ndarray
        Poses (..., 4, 4) and Jacobians (..., 6, n).

    """
    q = finite_array(q, 'q', (chain.n_joints,))
    rotations = rotations_about(np.array(chain.axes), q)
    pose = np.broadcast_to(np.eye(4), q.shape[:-1] + (4, 4)).copy()
    joint = np.zeros(q.shape[:-1] + (4, 4))
    joint[..., 3, 3] = 1.0
    axes, origins = [], []
    for k, (origin, axis) in enumerate(zip(chain.origin_matrices, np.array(chain.axes))):
        pose = pose @ origin
        axes.append(pose[..., :3, :3] @ axis)
        origins.append(pose[..., :3, 3])
        joint[..., :3, :3] = rotations[..., k, :, :]
        pose = pose @ joint
    pose = pose @ chain.tip_matrix
    z, o = np.stack(axes, -1), np.stack(origins, -1)
    linear = np.cross(z, pose[..., :3, 3, None] - o, axisa=-2, axisb=-2, axisc=-2)
    return pose, np.concatenate([linear, z], axis=-2)


def tip_acceleration(chain: SerialChain, q: npt.ArrayLike, qd: npt.ArrayLike,
                     qdd: npt.ArrayLike) -> np.ndarray:
    r"""
    Find the tip's linear and angular acceleration (..., 6), base frame: ``J qdd + J' qd``.

    Outwards over the joints, in the base frame: ``omega_i = omega_{i-1} + z_i qd_i``,
    ``alpha_i = alpha_{i-1} + z_i qdd_i + omega_{i-1} x z_i qd_i``; a point ``r`` fixed in
    the last body accelerates by ``alpha x r + omega x (omega x r)`` about each joint origin,
    summed as the chain of origins. With ``qdd = 0`` this is the bias ``dJ/dt qd`` that a
    Cartesian path's joint accelerations need. Units: m/s^2, rad/s^2.
    """
    n = chain.n_joints
    q, qd, qdd = (finite_array(v, name, (n,))
                  for v, name in ((q, 'q'), (qd, 'qd'), (qdd, 'qdd')))
    rotations = rotations_about(np.array(chain.axes), q)
    lead = np.broadcast_shapes(q.shape, qd.shape, qdd.shape)[:-1]
    frame = np.broadcast_to(np.eye(3), lead + (3, 3))
    origin = np.zeros(lead + (3,))
    omega, alpha, linear = (np.zeros(lead + (3,)) for _ in range(3))
    for k, (matrix, axis) in enumerate(zip(chain.origin_matrices, np.array(chain.axes))):
        step = frame @ matrix[:3, 3]
        linear = linear + np.cross(alpha, step) + np.cross(omega, np.cross(omega, step))
        origin = origin + step
        frame = frame @ matrix[:3, :3]
        z = frame @ axis
        alpha = alpha + z * qdd[..., k, None] + np.cross(omega, z * qd[..., k, None])
        omega = omega + z * qd[..., k, None]
        frame = frame @ rotations[..., k, :, :]
    step = frame @ chain.tip_matrix[:3, 3]
    linear = linear + np.cross(alpha, step) + np.cross(omega, np.cross(omega, step))
    return np.concatenate([linear, alpha], axis=-1)
