# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""
Elementwise maths for one sample (Python floats) or a batch (1-D NumPy arrays).

The kinematics formulas are written once, over *columns* that are either
floats or arrays of one shape, with ``+ - * /``, comparisons, ``& |`` and
the functions of a namespace ``xp`` (``cos_sin`` of one column,
``cos_sin_many`` of a sequence of them): :data:`SCALAR` (the ``math`` module:
no per-call array overhead, for a single pose) or :data:`ARRAY` (NumPy, for
batches). This is the array-API pattern of passing the namespace explicitly.
"""

import math
from types import SimpleNamespace

import numpy as np


def _array_cos_sin(angle):
    r"""
    Cosine and sine of an array from one half-angle tangent.

    .. math::

        t = \tan(x / 2), \quad \cos x = \frac{2}{1 + t^2} - 1, \quad
        \sin x = \frac{2 t}{1 + t^2}

    Accurate to about one ulp of ``max(1, |x|)``, also near ``x = pi`` where
    ``t`` is large. NumPy vectorises float64 ``tan`` with SIMD where its
    ``cos`` and ``sin`` can run scalar, so this is several times faster than
    calling both (``bench/`` measures the kernels).
    """
    t = np.tan(0.5 * angle)
    two_over = 2.0 / (1.0 + t * t)
    return two_over - 1.0, two_over * t


def _scalar_cos_sin(angle: float) -> tuple[float, float]:
    return math.cos(angle), math.sin(angle)


def _scalar_cos_sin_many(angles) -> tuple[list[float], list[float]]:
    return [math.cos(angle) for angle in angles], [math.sin(angle) for angle in angles]


SCALAR = SimpleNamespace(
    atan2=math.atan2, sqrt=math.sqrt, asin=math.asin, cos_sin=_scalar_cos_sin,
    cos_sin_many=_scalar_cos_sin_many,
    where=lambda condition, if_true, if_false: if_true if condition else if_false,
    clip=lambda value, low, high: min(max(value, low), high), minimum=min, maximum=max)
"""Python floats through the ``math`` module."""

ARRAY = SimpleNamespace(
    atan2=np.arctan2, sqrt=np.sqrt, asin=np.arcsin, cos_sin=_array_cos_sin,
    cos_sin_many=lambda columns: _array_cos_sin(np.asarray(columns)),
    where=np.where, clip=np.clip, minimum=np.minimum, maximum=np.maximum)
"""1-D float64 arrays through NumPy."""
