# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""
Property tests of the 6-link IK on, near and far from every singular set and at joint limits.

Poses are built from exact configurations by forward kinematics (itself checked
against an explicit product of DH matrices in ``test_dh.py``). Properties: every
pose gets a valid solution, every valid solution reproduces the pose to 1e-9 m
and rad, and where no joint is free the original configuration (modulo 2 pi) is
among the valid solutions. ``HYPOTHESIS_PROFILE=thorough`` draws twenty times as
many examples (conftest.py).
"""

import math

from hypothesis import assume, given, strategies as st
import numpy as np

from robot_kinematics.core.angles import wrap_to_pi
from robot_kinematics.core.dh import forward_kinematics
from robot_kinematics.core.ik import solve_ik
from robot_kinematics.core.ik_solutions import IKSolutions, LIMIT_TOLERANCE
from robot_kinematics.core.models import SixLinkArm

ARM = SixLinkArm()
ANGLE = st.floats(-math.pi, math.pi)
OFFSET = st.sampled_from([0.0, 1e-12, -1e-12, 1e-10, -1e-10, 1e-7, -1e-7, 1e-5, -1e-4, 1e-2])
"""Distance from a singular set, rad: on it, in its tolerance band, and around it."""

TOLERANCE = 1e-9
"""The solver's default singularity threshold."""

ROUND_TRIP = 1e-9
"""Largest position (m) and orientation (rad) error of a valid solution."""


@st.composite
def configurations(draw):
    """Draw a configuration, optionally on or near each singular set (and so their crossings)."""
    q = np.array([draw(ANGLE) for _ in range(6)])
    if draw(st.booleans()):  # elbow stretched (0) or folded (pi)
        q[2] = draw(st.sampled_from([0.0, math.pi])) + draw(OFFSET)
    if draw(st.booleans()):  # wrist: theta5 = 0 or pi, the approach normal to the arm plane
        q[4] = draw(st.sampled_from([0.0, math.pi])) + draw(OFFSET)
    reach = ARM.l2 * math.cos(q[1]) + ARM.l3 * math.cos(q[1] + q[2])
    if draw(st.booleans()) and abs(reach) <= ARM.l4:
        # Shoulder: the wrist point on the base axis, l2 c2 + l3 c23 + l4 c234 = 0.
        pitch = draw(st.sampled_from([1.0, -1.0])) * math.acos(-reach / ARM.l4)
        q[3] = pitch - q[1] - q[2] + draw(OFFSET)
    return q


def conditioning(q):
    """
    Estimate the angle error of the solution nearest ``q``, rad, from the rounding of its pose.

    Each nearly free set divides the error by the distance to it: ``|sin theta5|``
    (wrist), the wrist point's distance from the base axis in m (shoulder), joint
    4's distance from the shoulder in m (the folded elbow with ``l2 == l3``, where
    theta2 is free); they compound. Within the solver's tolerance of one of them,
    or of the stretched or folded elbow (which the solver then makes exactly so),
    a joint counts as free: infinite error. Near the elbow ``|sin theta3|``
    divides the error too, but theta3 is still found to the square root of it.
    """
    c2, c23, c234 = np.cos(q[1]), np.cos(q[1] + q[2]), np.cos(q[1] + q[2] + q[3])
    wrist_radius = abs(ARM.l2 * c2 + ARM.l3 * c23 + ARM.l4 * c234)
    joint4_radius = math.sqrt(abs(ARM.l2 ** 2 + ARM.l3 ** 2
                                  + 2 * ARM.l2 * ARM.l3 * math.cos(q[2])))
    to_stretched = ARM.l2 + ARM.l3 - joint4_radius
    to_folded = joint4_radius - abs(ARM.l2 - ARM.l3)
    distances = (abs(math.sin(q[4])), wrist_radius, joint4_radius)
    if min(distances + (to_stretched, to_folded)) < 2 * TOLERANCE:
        return math.inf
    error = 1e-15
    for distance in distances:
        error *= 1.0 + 1.0 / distance
    return error + min(error / abs(math.sin(q[2])), math.sqrt(error))


def assert_reproduces(arm, q, solutions):
    pose = forward_kinematics(arm.chain, q)
    assert solutions.valid.any(), solutions.status
    fk = forward_kinematics(arm.chain, solutions.q[solutions.valid])
    assert np.abs(fk[:, :3, 3] - pose[:3, 3]).max() <= ROUND_TRIP
    assert np.abs(fk[:, :3, :3] - pose[:3, :3]).max() <= ROUND_TRIP
    assert solutions.position_error[solutions.valid].max() <= ROUND_TRIP
    assert solutions.orientation_error[solutions.valid].max() <= ROUND_TRIP


def gap_to(solutions, q) -> float:
    """Largest joint difference, modulo 2 pi, between ``q`` and its nearest valid solution."""
    gaps = np.abs(wrap_to_pi(solutions.q - q)).max(axis=-1)
    return float(np.where(solutions.valid, gaps, np.inf).min())


@given(configurations())
def test_every_pose_near_any_singularity_is_solved_and_reproduced(q):
    pose = forward_kinematics(ARM.chain, q)
    batch_of_one = solve_ik(ARM, pose[None])  # the array path; one pose alone runs on floats
    first_of_batch = IKSolutions(*(getattr(batch_of_one, name)[0] for name in (
        'q', 'status', 'position_error', 'orientation_error')))
    for solutions in (solve_ik(ARM, pose), first_of_batch):
        assert_reproduces(ARM, q, solutions)
        error = conditioning(q)
        if error < 1e-3:  # beyond that a joint is as good as free
            assert gap_to(solutions, q) <= 1e-9 + 10.0 * error


@given(st.lists(ANGLE, min_size=6, max_size=6),
       st.lists(st.floats(0.1, 7.0), min_size=6, max_size=6),
       st.lists(st.sampled_from(['lower', 'upper', 'inside']), min_size=6, max_size=6),
       st.booleans())
def test_a_configuration_at_or_within_its_joint_limits_is_found(q, widths, where, wrap):
    """Limits drawn around q: some joints exactly at a limit, windows under and over 2 pi."""
    q, widths = np.array(q), np.array(widths)
    lower = np.where(np.array(where) == 'lower', q,
                     np.where(np.array(where) == 'upper', q - widths, q - 0.5 * widths))
    arm = SixLinkArm(lower=tuple(lower), upper=tuple(lower + widths))
    q = np.clip(q, arm.lower, arm.upper)
    # Where a joint is free the representative is chosen for reach, not for the limits; and a
    # configuration exactly on its limits is found when the solve's error is below the
    # tolerance the limits allow.
    assume(10.0 * conditioning(q) < LIMIT_TOLERANCE)
    solutions = solve_ik(arm, forward_kinematics(arm.chain, q), wrap=wrap)
    assert_reproduces(arm, q, solutions)
    assert gap_to(solutions, q) <= 1e-9 + 10.0 * conditioning(q)
    assert (solutions.q[solutions.valid] >= np.array(arm.lower) - LIMIT_TOLERANCE).all()
    assert (solutions.q[solutions.valid] <= np.array(arm.upper) + LIMIT_TOLERANCE).all()
