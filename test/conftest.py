# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""Shared fixtures: seeded random generators and the default arms."""

import numpy as np
import pytest

from robot_kinematics.core.models import SixLinkArm, ThreeLinkArm


@pytest.fixture
def rng():
    return np.random.default_rng(20261214)


@pytest.fixture
def arm6():
    return SixLinkArm()


@pytest.fixture
def arm3():
    return ThreeLinkArm()
