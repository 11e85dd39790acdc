# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""Quaternion conversions against axis-angle rotations built by hand."""

import numpy as np
import pytest

from robot_kinematics.core.rotations import pose_matrices, quaternions_from_matrices


def rodrigues(axis, angle):
    axis = np.asarray(axis) / np.linalg.norm(axis)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + np.sin(angle) * k + (1 - np.cos(angle)) * k @ k


def test_quaternions_round_trip_through_axis_angle(rng):
    for _ in range(500):
        axis, angle = rng.normal(size=3), rng.uniform(-np.pi, np.pi)
        quaternion = np.append(np.sin(angle / 2) * axis / np.linalg.norm(axis), np.cos(angle / 2))
        pose = pose_matrices([1.0, 2.0, 3.0], quaternion)
        np.testing.assert_allclose(pose[:3, :3], rodrigues(axis, angle), atol=1e-14)
        np.testing.assert_allclose(quaternions_from_matrices(pose[:3, :3]),
                                   quaternion * np.sign(quaternion[3]), atol=1e-14)


def test_rounded_quaternions_are_normalised_and_bad_ones_rejected():
    rounded = pose_matrices([0, 0, 0], [0, 0, 0.7071, 0.7071])
    np.testing.assert_allclose(rounded[:3, :3], rodrigues([0, 0, 1], np.pi / 2), atol=1e-12)
    with pytest.raises(ValueError, match='norm 0'):
        pose_matrices([0, 0, 0], [0, 0, 0, 0])
    with pytest.raises(ValueError, match='norm 2'):
        pose_matrices([0, 0, 0], [0, 0, 0, 2])
