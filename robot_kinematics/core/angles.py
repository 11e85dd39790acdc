# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""Angle helpers, in radians."""

import numpy as np

from robot_kinematics.core.backend import ARRAY


def wrap_to_pi(angle, xp=ARRAY):
    r"""
    Wrap angles to the half-open interval (-pi, pi].

    .. math:: w = x - 2\pi \lceil (x - \pi) / 2\pi \rceil

    ``angle`` is a float (with ``xp=SCALAR``) or array_like.
    """
    if xp is ARRAY:
        angle = np.asarray(angle, dtype=np.float64)
    return angle - 2.0 * np.pi * xp.ceil((angle - np.pi) / (2.0 * np.pi))
