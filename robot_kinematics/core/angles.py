# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""Angle helpers, in radians."""

import math

import numpy as np
import numpy.typing as npt

TURN = 2.0 * math.pi


def wrap_to_pi(angle: npt.ArrayLike) -> np.ndarray:
    r"""
    Wrap angles to the half-open interval (-pi, pi].

    .. math:: w = x - 2\pi \lceil (x - \pi) / 2\pi \rceil
    """
    angle = np.asarray(angle, dtype=np.float64)
    return angle - TURN * np.ceil((angle - np.pi) / TURN)


def wrap_angle(angle: float) -> float:
    """Wrap one angle (a Python float) to (-pi, pi], as :func:`wrap_to_pi` does."""
    return angle - TURN * math.ceil((angle - math.pi) / TURN)
