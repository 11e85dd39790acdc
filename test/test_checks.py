# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""The checks of a received trajectory, apart from its conversion and without DDS."""

import re

import numpy as np
import pytest
from robot_kinematics.ros import checks
from robot_kinematics.ros.checks import check_times, check_trajectory
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

NAMES = ['a', 'b', 'c']


def trajectory(points, names=NAMES):
    return JointTrajectory(joint_names=names, points=[JointTrajectoryPoint(**p) for p in points])


def test_a_trajectory_with_or_without_rates_passes():
    full = {'positions': [0.0] * 3, 'velocities': [0.0] * 3, 'accelerations': [0.0] * 3}
    assert check_trajectory(trajectory([full]), NAMES, 10) is True
    assert check_trajectory(trajectory([{'positions': [0.0] * 3}] * 3), ['c', 'a', 'b'], 10) \
        is False


@pytest.mark.parametrize('points, names, words', [
    ([], NAMES, 'no points'),
    ([{'positions': [0.0] * 3}] * 11, NAMES, 'more than max_points (10)'),
    ([{'positions': [0.0] * 3}] * 3, ['a', 'b', 'x'], "unknown ['x']; missing ['c']"),
    ([{'positions': [0.0] * 2}] * 3, NAMES, 'point 0 has 2 positions for 3 joints'),
    ([{'positions': [0.0] * 3, 'velocities': [0.0] * 3}, {'positions': [0.0] * 3}] * 2, NAMES,
     'some points have velocities and some do not'),
    ([{'positions': [0.0] * 3, 'velocities': [0.0] * 3}] * 3, NAMES, 'but not both'),
    ([{'positions': [0.0] * 3}] * 2, NAMES, 'cannot be derived from fewer than 3 points'),
])
def test_a_bad_trajectory_is_refused_saying_why(points, names, words):
    with pytest.raises(ValueError, match=re.escape(words)):
        check_trajectory(trajectory(points, names), NAMES, 10)


@pytest.mark.parametrize('time_ns, words', [
    ([0, -5], 'point 1 has a negative time_from_start'),
    ([0, 10, 10], 'point 2 is at 1e-08 s, after 1e-08 s'),
])
def test_times_must_be_positive_and_increase(time_ns, words):
    with pytest.raises(ValueError, match=words):
        check_times(np.array(time_ns, dtype=np.int64))


@pytest.mark.parametrize('names, others, details', [
    (['b', 'a', 'c'], False, ''),
    (['b', 'a', 'c', 'gripper'], True, ''),
    (['b', 'a', 'c', 'gripper'], False, "unknown ['gripper']"),
    (['a', 'a', 'c'], False, "repeated ['a']; missing ['b']"),
    (['a', 'a', 'c', 'x', 'x'], True, "repeated ['a']; missing ['b']"),
])
def test_joint_mismatch_says_what_differs(names, others, details):
    assert checks.joint_mismatch(names, ['a', 'b', 'c'], others) == details
