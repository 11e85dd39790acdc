# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""
Closed-form inverse kinematics of the 6-link arm (paper section 2, SPEC 1).

Units: metres and radians; poses are ``T_base_tool`` (tool frame to base
frame, columns ``[n o a p]``). The paper's geometric procedure:

1. wrist point ``P5 = p - le a``;
2. ``theta1 = atan2(P5y, P5x)`` (front) or that plus pi (back);
3. joint 4 at ``P4 = P5 - l4 u``, ``u`` the unit projection of ``a`` on the
   arm plane, whose pitch is ``psi = theta2 + theta3 + theta4``;
4. ``theta2, theta3`` from the triangle shoulder-elbow-P4, two elbows;
5. ``theta4 = psi - theta2 - theta3``;
6. ``theta5 = atan2(a . u, -a . z1)``, ``z1`` the arm plane's normal;
7. ``theta6 = atan2(n . y5, n . x5)``.

Taking ``u`` along the projection of ``a`` fixes ``sin theta5 >= 0``: this is
the paper's family of four solutions. Its mirror with ``u -> -u`` (the wrist
flipped, ``theta5 -> -theta5``) also reaches the pose; the paper does not count
it and returns it only when asked (``wrist_flip=True``); README, "Where the
paper is wrong".

The back-facing solutions follow from the front ones by the arm's mirror
symmetry about the base axis: ``(theta1 + pi, pi - theta2, -theta3,
-theta4, pi - theta5, theta6 + pi)``.
"""

from dataclasses import dataclass
from enum import IntEnum

import numpy as np
import numpy.typing as npt

from robot_kinematics.core.angles import wrap_to_pi
from robot_kinematics.core.dh import _compose
from robot_kinematics.core.models import SixLinkArm
from robot_kinematics.core.validation import batch, finite_array, first_bad, SampleError

CONFIGURATIONS = ('front_elbow_up', 'front_elbow_down', 'back_elbow_up', 'back_elbow_down')
"""Labels of the four solutions, in the order every result holds them.

``front`` faces the wrist point (``theta1 = atan2(P5y, P5x)``), ``back`` faces
away from it. ``elbow_up`` is ``theta3 <= 0`` facing front and its mirror
``theta3 >= 0`` facing back (the elbow above the shoulder-to-joint-4 line when
joint 4 is in front of the base axis). This is the order of the paper's Table 1.
"""

BLOCK_SIZE = 8192
"""Poses solved per pass, so that the work arrays stay in the CPU cache."""

RIGIDITY_TOLERANCE = 1e-6
"""Largest accepted deviation of a pose's rotation from orthonormal."""


class IKStatus(IntEnum):
    """Why a solution is or is not valid; higher values win when several apply."""

    OK = 0
    ELBOW_SINGULAR = 1
    WRIST_SINGULAR = 2
    SHOULDER_SINGULAR = 3
    JOINT_LIMIT = 4
    OUT_OF_REACH = 5


@dataclass(frozen=True)
class IKSolutions:
    """
    The four solutions for each pose.

    Attributes
    ----------
    q : numpy.ndarray, shape (..., 4, 6)
        Joint angles, rad, in the order of :data:`CONFIGURATIONS`.
    status : numpy.ndarray of int8, shape (..., 4)
        :class:`IKStatus` of each solution.
    position_error : numpy.ndarray, shape (..., 4)
        Distance between the forward kinematics of ``q`` and the requested
        tool position, m.
    orientation_error : numpy.ndarray, shape (..., 4)
        Angle of the rotation between the forward kinematics of ``q`` and the
        requested orientation, rad.
    """

    q: np.ndarray
    status: np.ndarray
    position_error: np.ndarray
    orientation_error: np.ndarray

    @property
    def valid(self) -> np.ndarray:
        """True where a solution is regular, within the limits and in reach."""
        return self.status == IKStatus.OK


def solve_ik(arm: SixLinkArm, T_base_tool: npt.ArrayLike, wrap: bool = True,
             wrist_flip: bool = False, tolerance: float = 1e-9) -> IKSolutions:
    """
    All four closed-form solutions for one pose or a batch of poses.

    Parameters
    ----------
    arm : SixLinkArm
    T_base_tool : array_like, shape (..., 4, 4)
        Requested tool poses; the rotation must be orthonormal and right-handed.
    wrap : bool
        Wrap angles to (-pi, pi]; False keeps the raw branch values.
    wrist_flip : bool
        Return the four solutions with ``sin theta5 <= 0`` (``u -> -u``)
        instead of the paper's four with ``sin theta5 >= 0``.
    tolerance : float
        Singularity threshold: the wrist point closer than this to the base
        axis (m), ``|sin theta5|`` below it, or ``1 - |cos theta3|`` below it.

    Returns
    -------
    IKSolutions
        Degenerate cases get a deterministic representative and a status, never
        NaN: out of reach, the nearest stretched or folded elbow; shoulder
        singular, theta1 along the approach vector's horizontal part; wrist
        singular, link 4 pointing from the shoulder to the wrist point.
    """
    pose, lead = batch(finite_array(T_base_tool, 'T_base_tool', (4, 4)), 2)
    _check_rigid(pose)
    parts = [_solve_block(arm, pose[start:start + BLOCK_SIZE], wrap, wrist_flip, tolerance)
             for start in range(0, pose.shape[0], BLOCK_SIZE)]
    q, status, position_error, orientation_error = (
        np.concatenate(arrays) if len(parts) != 1 else arrays[0] for arrays in zip(*parts))
    return IKSolutions(q.reshape(lead + (4, 6)), status.reshape(lead + (4,)),
                       position_error.reshape(lead + (4,)), orientation_error.reshape(lead + (4,)))


def _check_rigid(pose: np.ndarray) -> None:
    """Raise ``ValueError`` naming the first pose that is not a rigid transform."""
    rotation = pose[:, :3, :3]
    gram = np.einsum('nji,njk->nik', rotation, rotation)
    deviation = np.abs(gram - np.eye(3)).max(axis=(1, 2), initial=0.0)
    bad = (deviation > RIGIDITY_TOLERANCE) | (np.linalg.det(rotation) < 0.0)
    bad |= np.abs(pose[:, 3] - (0.0, 0.0, 0.0, 1.0)).max(axis=1, initial=0.0) > 0.0
    index = first_bad(bad)
    if index is not None:
        raise SampleError(index, f'pose {index} is not a rigid transform: its rotation must be '
                         f'orthonormal and right-handed and its last row [0 0 0 1]')


def _solve_block(arm: SixLinkArm, pose: np.ndarray, wrap: bool, wrist_flip: bool,
                 tolerance: float):
    (nx, _, ax, px), (ny, _, ay, py), (nz, _, az, pz) = np.moveaxis(pose[:, :3], 0, -1)
    wrist_x, wrist_y, wrist_z = px - arm.le * ax, py - arm.le * ay, pz - arm.le * az

    shoulder_singular = np.hypot(wrist_x, wrist_y) < tolerance
    theta1 = np.where(shoulder_singular, np.arctan2(ay, ax), np.arctan2(wrist_y, wrist_x))
    c1, s1 = np.cos(theta1), np.sin(theta1)
    # Arm-plane coordinates: r along x1 (horizontal, facing front), h up from
    # the shoulder, and the component along the plane's normal z1 = (s1, -c1, 0).
    wrist_r, wrist_h = wrist_x * c1 + wrist_y * s1, wrist_z - arm.l1
    a_r, a_n = ax * c1 + ay * s1, ax * s1 - ay * c1
    n_r, n_n = nx * c1 + ny * s1, nx * s1 - ny * c1
    sin5 = np.hypot(a_r, az)
    wrist_singular = sin5 < tolerance
    psi = np.where(wrist_singular, np.arctan2(wrist_h, wrist_r), np.arctan2(az, a_r))
    if wrist_flip:
        psi, sin5 = np.where(wrist_singular, psi, psi + np.pi), -sin5
    cos_psi, sin_psi = np.cos(psi), np.sin(psi)

    joint4_r, joint4_h = wrist_r - arm.l4 * cos_psi, wrist_h - arm.l4 * sin_psi
    cos3 = ((joint4_r ** 2 + joint4_h ** 2 - arm.l2 ** 2 - arm.l3 ** 2)
            / (2.0 * arm.l2 * arm.l3))
    out_of_reach = np.abs(cos3) > 1.0 + tolerance
    elbow_singular = 1.0 - np.abs(cos3) < tolerance
    cos3 = np.clip(cos3, -1.0, 1.0)
    theta3 = np.arccos(cos3)
    beta = np.arctan2(arm.l3 * np.sin(theta3), arm.l2 + arm.l3 * cos3)
    gamma = np.arctan2(joint4_h, joint4_r)

    theta5 = np.arctan2(sin5, -a_n)
    cos5 = -a_n
    # x5 = c5 x4 + s5 z1 and y5 = x4 x z1, with x4 = (cos_psi c1, cos_psi s1, sin_psi).
    theta6 = np.arctan2(sin_psi * n_r - cos_psi * nz,
                        cos5 * (cos_psi * n_r + sin_psi * nz) + sin5 * n_n)

    n_poses = pose.shape[0]
    q = np.empty((n_poses, 4, 6))
    q[:, 0, 0] = q[:, 1, 0] = theta1
    q[:, 0, 1], q[:, 0, 2] = gamma + beta, -theta3
    q[:, 1, 1], q[:, 1, 2] = gamma - beta, theta3
    q[:, :2, 3] = psi[:, None] - q[:, :2, 1] - q[:, :2, 2]
    q[:, :2, 4] = theta5[:, None]
    q[:, :2, 5] = theta6[:, None]
    q[:, 2:] = q[:, :2] * (1.0, -1.0, -1.0, -1.0, -1.0, 1.0) + (np.pi, np.pi, 0.0, 0.0, np.pi, np.pi)
    if wrap:
        q = wrap_to_pi(q)

    status = np.zeros((n_poses, 4), dtype=np.int8)
    for flag, code in ((elbow_singular, IKStatus.ELBOW_SINGULAR),
                       (wrist_singular, IKStatus.WRIST_SINGULAR),
                       (shoulder_singular, IKStatus.SHOULDER_SINGULAR)):
        status[flag] = code
    beyond_limits = ((q < arm.lower) | (q > arm.upper)).any(axis=2)
    status[beyond_limits] = IKStatus.JOINT_LIMIT
    status[out_of_reach] = IKStatus.OUT_OF_REACH

    position_error, orientation_error = _residuals(arm, q.reshape(-1, 6), pose)
    return q, status, position_error.reshape(n_poses, 4), orientation_error.reshape(n_poses, 4)


def _residuals(arm: SixLinkArm, q: np.ndarray, pose: np.ndarray):
    """
    Position (m) and rotation angle (rad) errors of the forward kinematics.

    ``q`` holds four solutions per pose. The angle uses
    ``||R_fk - R||_F = 2 sqrt(2) sin(angle / 2)``, accurate near zero.
    """
    rotation_fk, position_fk = _compose(arm.chain, q.T)
    n_solutions = q.shape[0]
    rotation_goal = np.repeat(np.moveaxis(pose[:, :3, :3], 0, -1), 4, axis=-1)
    position_goal = np.repeat(pose[:, :3, 3].T, 4, axis=-1)
    position_error = np.sqrt(((position_fk - position_goal) ** 2).sum(axis=0))
    chord = np.sqrt(((rotation_fk - rotation_goal) ** 2).reshape(9, n_solutions).sum(axis=0))
    orientation_error = 2.0 * np.arcsin(np.minimum(chord / (2.0 * np.sqrt(2.0)), 1.0))
    return position_error, orientation_error


def rank_by_seed(solutions: IKSolutions, seed: npt.ArrayLike) -> np.ndarray:
    """
    Solution indices ordered by closeness to a seed configuration.

    Valid solutions come first, each group ordered by the Euclidean norm of
    the wrapped joint-angle difference ``wrap(q - seed)``.

    Parameters
    ----------
    solutions : IKSolutions
    seed : array_like, shape (6,) or broadcastable to ``solutions.q[..., 0, :]``
        Joint angles, rad.

    Returns
    -------
    numpy.ndarray of int, shape (..., 4)
    """
    seed = finite_array(seed, 'seed', (6,))
    distance = np.linalg.norm(wrap_to_pi(solutions.q - seed[..., None, :]), axis=-1)
    # Invalid solutions sort after every valid one; distances are at most 2 pi sqrt(6).
    return np.argsort(distance + 100.0 * ~solutions.valid, axis=-1, kind='stable')
