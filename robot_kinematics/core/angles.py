# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""Angle helpers, in radians."""

import numpy as np
import numpy.typing as npt


def wrap_to_pi(angle: npt.ArrayLike) -> np.ndarray:
    r"""
    Wrap angles to the half-open interval (-pi, pi].

    .. math:: w = x - 2\pi \lceil (x - \pi) / 2\pi \rceil
    """
    angle = np.asarray(angle, dtype=np.float64)
    return angle - 2.0 * np.pi * np.ceil((angle - np.pi) / (2.0 * np.pi))
