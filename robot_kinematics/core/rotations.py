# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""
Unit quaternions and homogeneous transforms.

Quaternions are ``(x, y, z, w)`` as in ``geometry_msgs/Quaternion``;
positions in metres. A quaternion counts as unit when its norm is within
:data:`UNIT_TOLERANCE` of 1; it is then normalised, so that values typed with
four or five digits (0.7071) are accepted.
"""

import numpy as np
import numpy.typing as npt

from robot_kinematics.core.validation import finite_array, first_bad, SampleError

UNIT_TOLERANCE = 1e-4
"""Largest accepted ``| |q| - 1 |`` of an input quaternion."""


def pose_matrices(position: npt.ArrayLike, quaternion_xyzw: npt.ArrayLike) -> np.ndarray:
    r"""
    Build homogeneous transforms from positions and unit quaternions.

    .. math::

        R = I + 2 w [v]_\times + 2 [v]_\times^2, \quad v = (x, y, z)

    Parameters
    ----------
    position : array_like, shape (..., 3)
        m.
    quaternion_xyzw : array_like, shape (..., 4)
        Unit quaternions ``(x, y, z, w)``.

    Returns
    -------
    numpy.ndarray, shape (..., 4, 4)

    Raises
    ------
    SampleError
        For a quaternion whose norm is not 1 within :data:`UNIT_TOLERANCE`.

    """
    position = finite_array(position, 'position', (3,))
    quaternion = finite_array(quaternion_xyzw, 'quaternion', (4,))
    with np.errstate(over='ignore'):  # a huge quaternion has norm inf, refused just below
        norm = np.linalg.norm(quaternion, axis=-1)
    index = first_bad(np.ravel(np.abs(norm - 1.0) > UNIT_TOLERANCE))
    if index is not None:
        raise SampleError(index, f'quaternion {index} has norm {np.ravel(norm)[index]:.6g}, '
                          f'not 1 (a rotation needs a unit quaternion)')
    if position.ndim == 1 and quaternion.ndim == 1:
        return _one_pose(position.tolist(), (quaternion / norm).tolist())
    x, y, z, w = np.moveaxis(quaternion / norm[..., None], -1, 0)
    pose = np.zeros(np.broadcast_shapes(position.shape[:-1], quaternion.shape[:-1]) + (4, 4))
    for i, row in enumerate(_rotation_rows(x, y, z, w)):
        pose[..., i, :3] = np.stack(row, axis=-1)
    pose[..., :3, 3] = position
    pose[..., 3, 3] = 1.0
    return pose


def _rotation_rows(x, y, z, w):
    """Return the rows of the rotation of unit quaternion ``(x, y, z, w)``: floats or arrays."""
    return ((1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)),
            (2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)),
            (2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)))


def _one_pose(position: list, quaternion: list) -> np.ndarray:
    """Build one transform on Python floats: no per-element array overhead."""
    rows = _rotation_rows(*quaternion)
    return np.array([[*rows[0], position[0]], [*rows[1], position[1]],
                     [*rows[2], position[2]], [0.0, 0.0, 0.0, 1.0]])


def quaternions_from_matrices(rotation: npt.ArrayLike) -> np.ndarray:
    """
    Convert rotation matrices to unit quaternions ``(x, y, z, w)`` with ``w >= 0``.

    Uses the largest of the four diagonal combinations for accuracy
    (Shepperd's method).

    Parameters
    ----------
    rotation : array_like, shape (..., 3, 3)
        Rotation matrices.

    Returns
    -------
    numpy.ndarray, shape (..., 4)

    """
    R = finite_array(rotation, 'rotation', (3, 3))
    trace = R[..., 0, 0] + R[..., 1, 1] + R[..., 2, 2]
    # 4 x^2, 4 y^2, 4 z^2, 4 w^2 from the diagonal; pick the largest.
    squares = np.stack([1 + 2 * R[..., 0, 0] - trace, 1 + 2 * R[..., 1, 1] - trace,
                        1 + 2 * R[..., 2, 2] - trace, 1 + trace], axis=-1)
    pick = np.argmax(squares, axis=-1)[..., None]
    scale = np.sqrt(np.take_along_axis(squares, pick, axis=-1)[..., 0]) * 2.0
    yz, zy = R[..., 1, 2], R[..., 2, 1]
    xz, zx = R[..., 0, 2], R[..., 2, 0]
    xy, yx = R[..., 0, 1], R[..., 1, 0]
    candidates = np.stack([
        np.stack([scale / 4, (xy + yx) / scale, (xz + zx) / scale, (zy - yz) / scale], -1),
        np.stack([(xy + yx) / scale, scale / 4, (yz + zy) / scale, (xz - zx) / scale], -1),
        np.stack([(xz + zx) / scale, (yz + zy) / scale, scale / 4, (yx - xy) / scale], -1),
        np.stack([(zy - yz) / scale, (xz - zx) / scale, (yx - xy) / scale, scale / 4], -1),
    ], axis=-2)
    quaternion = np.take_along_axis(candidates, pick[..., None], axis=-2)[..., 0, :]
    return quaternion * np.where(quaternion[..., 3:] < 0, -1.0, 1.0)
