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
from robot_kinematics.core.backend import ARRAY, SCALAR
from robot_kinematics.core.dh import compose
from robot_kinematics.core.models import SixLinkArm
from robot_kinematics.core.validation import batch, finite_array, first_bad, SampleError

CONFIGURATIONS = ('front_elbow_up', 'front_elbow_down', 'back_elbow_up', 'back_elbow_down')
"""Labels of the four solutions, in the order every result holds them.

``front`` faces the wrist point (``theta1 = atan2(P5y, P5x)``), ``back`` faces
away from it. ``elbow_up`` is ``theta3 <= 0`` facing front and its mirror
``theta3 >= 0`` facing back (the elbow above the shoulder-to-joint-4 line when
joint 4 is in front of the base axis). This is the order of the paper's Table 1.
"""

BLOCK_SIZE = 2048
"""Poses solved per pass, so that the work arrays stay in the CPU cache."""

RIGIDITY_TOLERANCE = 1e-6
"""Largest accepted deviation of a pose's rotation from orthonormal."""

POSITION_BOUND = 1e6
"""Largest accepted tool coordinate, m: far beyond any reach, and it keeps every
intermediate value finite."""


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
        """Flag the solutions that are regular, within the limits and in reach."""
        return self.status == IKStatus.OK


def solve_ik(arm: SixLinkArm, T_base_tool: npt.ArrayLike, wrap: bool = True,
             wrist_flip: bool = False, tolerance: float = 1e-9) -> IKSolutions:
    """
    Solve for all four closed-form solutions of one pose or a batch of poses.

    Parameters
    ----------
    arm : SixLinkArm
        The arm's model.
    T_base_tool : array_like, shape (4, 4) or (..., 4, 4)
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

    Raises
    ------
    SampleError
        For a pose that is not a rigid transform or lies beyond
        :data:`POSITION_BOUND`, naming the first one.

    """
    pose = finite_array(T_base_tool, 'T_base_tool', (4, 4))
    options = (wrap, wrist_flip, tolerance)
    if pose.ndim == 2:
        return _solve_one(arm, pose, *options)
    pose, lead = batch(pose, 2)
    _raise_for_first(np.abs(pose[:, :3, 3]).max(axis=1) > POSITION_BOUND, _too_far)
    parts = [_solve_block(arm, pose[start:start + BLOCK_SIZE], *options)
             for start in range(0, pose.shape[0], BLOCK_SIZE)]
    q, status, position_error, orientation_error, not_rigid = (
        np.concatenate(arrays) if len(parts) != 1 else arrays[0] for arrays in zip(*parts))
    _raise_for_first(not_rigid, _not_a_transform)
    return IKSolutions(q.reshape(lead + (4, 6)), status.reshape(lead + (4,)),
                       position_error.reshape(lead + (4,)), orientation_error.reshape(lead + (4,)))


def _raise_for_first(bad: np.ndarray, error) -> None:
    index = first_bad(bad)
    if index is not None:
        raise error(index)


def _not_a_transform(index: int) -> SampleError:
    return SampleError(index, f'pose {index} is not a rigid transform: its rotation must be '
                       f'orthonormal and right-handed and its last row [0 0 0 1]')


def _too_far(index: int) -> SampleError:
    return SampleError(index, f'pose {index} has a coordinate beyond {POSITION_BOUND:g} m')


def _solve_one(arm: SixLinkArm, pose: np.ndarray, wrap, wrist_flip, tolerance) -> IKSolutions:
    """Solve one pose on Python floats: no per-call array overhead."""
    entries = pose.ravel().tolist()
    columns = [entries[i::4][:3] for i in range(4)] + [entries[12:]]
    if max(abs(entries[3]), abs(entries[7]), abs(entries[11])) > POSITION_BOUND:
        raise _too_far(0)
    if _not_rigid(*columns):
        raise _not_a_transform(0)
    solutions, pose_status = _four_solutions(arm, *columns[0:4:2], columns[3], wrist_flip,
                                             tolerance, SCALAR)
    q = np.array(solutions)
    if wrap:
        q = wrap_to_pi(q)
    rows = q.tolist()
    residuals = np.array([_residuals(arm, row, columns[:4], SCALAR) for row in rows])
    status = np.array([_status(arm, row, pose_status, SCALAR) for row in rows], dtype=np.int8)
    return IKSolutions(q, status, residuals[:, 0], residuals[:, 1])


def _solve_block(arm: SixLinkArm, pose: np.ndarray, wrap, wrist_flip, tolerance):
    """Solve a block of poses on arrays; the four solutions stacked as (4, M) columns."""
    entries = np.ascontiguousarray(pose.reshape(-1, 16).T)
    columns = [entries[i:12:4] for i in range(4)] + [entries[12:]]
    not_rigid = _not_rigid(*columns)
    solutions, pose_status = _four_solutions(arm, *columns[0:4:2], columns[3], wrist_flip,
                                             tolerance, ARRAY)
    q = np.empty((6, 4, pose.shape[0]))
    for k, solution in enumerate(solutions):
        q[:, k] = solution
    if wrap:
        q = wrap_to_pi(q)
    status = np.broadcast_to(_status(arm, q, pose_status, ARRAY), q.shape[1:]).astype(np.int8)
    position_error, orientation_error = _residuals(arm, q, columns[:4], ARRAY)
    return (np.moveaxis(q, 0, -1).transpose(1, 0, 2), status.T, position_error.T,
            orientation_error.T, not_rigid)


def _not_rigid(n, o, a, p, bottom):
    """
    Flag the poses that are not rigid transforms within :data:`RIGIDITY_TOLERANCE`.

    ``n`` and ``o`` must be unit and orthogonal and ``a = n x o``, which also
    makes the rotation right-handed; the last row must be ``[0 0 0 1]``.
    """
    (nx, ny, nz), (ox, oy, oz), (ax, ay, az) = n, o, a
    deviations = (nx * nx + ny * ny + nz * nz - 1.0, ox * ox + oy * oy + oz * oz - 1.0,
                  nx * ox + ny * oy + nz * oz, ny * oz - nz * oy - ax,
                  nz * ox - nx * oz - ay, nx * oy - ny * ox - az)
    bad = (bottom[0] != 0.0) | (bottom[1] != 0.0) | (bottom[2] != 0.0) | (bottom[3] != 1.0)
    for deviation in deviations:
        bad = bad | (abs(deviation) > RIGIDITY_TOLERANCE)
    return bad


def _four_solutions(arm: SixLinkArm, n, a, p, wrist_flip: bool, tolerance: float, xp):
    """
    Follow the paper's procedure on columns of ``n``, ``a``, ``p``.

    Returns the four solutions in :data:`CONFIGURATIONS` order, each a list of
    six angle columns, and the :class:`IKStatus` code the pose gives all four.
    """
    (nx, ny, nz), (ax, ay, az), (px, py, pz) = n, a, p
    wrist_x, wrist_y, wrist_z = px - arm.le * ax, py - arm.le * ay, pz - arm.le * az

    shoulder_singular = wrist_x * wrist_x + wrist_y * wrist_y < tolerance * tolerance
    theta1 = xp.where(shoulder_singular, xp.atan2(ay, ax), xp.atan2(wrist_y, wrist_x))
    c1, s1 = xp.cos_sin(theta1)
    # Arm-plane coordinates: r along x1 (horizontal, facing front), h up from
    # the shoulder, and the component along the plane's normal z1 = (s1, -c1, 0).
    wrist_r, wrist_h = wrist_x * c1 + wrist_y * s1, wrist_z - arm.l1
    a_r, a_n = ax * c1 + ay * s1, ax * s1 - ay * c1
    n_r, n_n = nx * c1 + ny * s1, nx * s1 - ny * c1
    sin5 = xp.sqrt(a_r * a_r + az * az)
    wrist_singular = sin5 < tolerance
    psi = xp.where(wrist_singular, xp.atan2(wrist_h, wrist_r), xp.atan2(az, a_r))
    if wrist_flip:
        psi, sin5 = xp.where(wrist_singular, psi, psi + np.pi), -sin5
    cos_psi, sin_psi = xp.cos_sin(psi)

    joint4_r, joint4_h = wrist_r - arm.l4 * cos_psi, wrist_h - arm.l4 * sin_psi
    cos3 = ((joint4_r * joint4_r + joint4_h * joint4_h - (arm.l2 ** 2 + arm.l3 ** 2))
            / (2.0 * arm.l2 * arm.l3))
    out_of_reach = abs(cos3) > 1.0 + tolerance
    elbow_singular = 1.0 - abs(cos3) < tolerance
    cos3 = xp.clip(cos3, -1.0, 1.0)
    sin3 = xp.sqrt((1.0 - cos3) * (1.0 + cos3))
    theta3 = xp.atan2(sin3, cos3)
    beta = xp.atan2(arm.l3 * sin3, arm.l2 + arm.l3 * cos3)
    gamma = xp.atan2(joint4_h, joint4_r)

    cos5 = -a_n
    theta5 = xp.atan2(sin5, cos5)
    # x5 = c5 x4 + s5 z1 and y5 = x4 x z1, with x4 = (cos_psi c1, cos_psi s1, sin_psi).
    theta6 = xp.atan2(sin_psi * n_r - cos_psi * nz,
                      cos5 * (cos_psi * n_r + sin_psi * nz) + sin5 * n_n)

    up = [theta1, gamma + beta, -theta3, psi - gamma - beta + theta3, theta5, theta6]
    down = [theta1, gamma - beta, theta3, psi - gamma + beta - theta3, theta5, theta6]
    # Codes are ordered by precedence, so the status is the largest that applies.
    pose_status = IKStatus.OK
    for code, applies in ((IKStatus.OUT_OF_REACH, out_of_reach),
                          (IKStatus.SHOULDER_SINGULAR, shoulder_singular),
                          (IKStatus.WRIST_SINGULAR, wrist_singular),
                          (IKStatus.ELBOW_SINGULAR, elbow_singular)):
        pose_status = xp.maximum(pose_status, code * applies)
    return [up, down, _mirrored(up), _mirrored(down)], pose_status


def _mirrored(q):
    """Mirror a front solution to its back-facing twin (symmetry about the base axis)."""
    return [q[0] + np.pi, np.pi - q[1], -q[2], -q[3], np.pi - q[4], q[5] + np.pi]


def _status(arm: SixLinkArm, q, pose_status, xp):
    """Return the :class:`IKStatus` of a solution (columns): the pose's, or JOINT_LIMIT."""
    if not arm.limited_joints:
        return pose_status
    beyond_limits = False
    for k, low, high in arm.limited_joints:
        beyond_limits = beyond_limits | (q[k] < low) | (q[k] > high)
    return xp.maximum(pose_status, IKStatus.JOINT_LIMIT * beyond_limits)


def _residuals(arm: SixLinkArm, q, goal, xp):
    """
    Measure position (m) and rotation angle (rad) errors of the FK of ``q``.

    ``goal`` holds the requested ``n, o, a, p`` columns. The angle uses
    ``||R_fk - R||_F = 2 sqrt(2) sin(angle / 2)``, accurate near zero.
    """
    (nx, ny, nz), (ox, oy, oz), (ax, ay, az), (px, py, pz) = compose(arm.chain, q, xp)
    (gnx, gny, gnz), (gox, goy, goz), (gax, gay, gaz), (gpx, gpy, gpz) = goal
    position_sq = (px - gpx) ** 2 + (py - gpy) ** 2 + (pz - gpz) ** 2
    chord_sq = ((nx - gnx) ** 2 + (ny - gny) ** 2 + (nz - gnz) ** 2
                + (ox - gox) ** 2 + (oy - goy) ** 2 + (oz - goz) ** 2
                + (ax - gax) ** 2 + (ay - gay) ** 2 + (az - gaz) ** 2)
    half_chord = xp.minimum(xp.sqrt(chord_sq) * (0.5 / np.sqrt(2.0)), 1.0)
    return xp.sqrt(position_sq), 2.0 * xp.asin(half_chord)


def rank_by_seed(solutions: IKSolutions, seed: npt.ArrayLike) -> np.ndarray:
    """
    Order solution indices by closeness to a seed configuration.

    Valid solutions come first, each group ordered by the Euclidean norm of
    the wrapped joint-angle difference ``wrap(q - seed)``.

    Parameters
    ----------
    solutions : IKSolutions
        What :func:`solve_ik` returned.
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
