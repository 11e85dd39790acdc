# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""``robot-kinematics demo``: the experiment through the four nodes over DDS, and the figures."""

from robot_kinematics.cli import common

HELP = 'the experiment through the four nodes over DDS, and the figures'


def add_arguments(_parser) -> None:
    """Take no arguments."""


def run(_args) -> None:
    """Run the demo; it prints as it goes."""
    from robot_kinematics.ros import demo
    if demo.run():
        raise common.NoSolution('the demo did not complete', None)
