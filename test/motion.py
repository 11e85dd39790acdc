# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""A known smooth joint motion (a sine per joint) and the filter error bound it allows."""

import numpy as np

AMPLITUDE = np.array([0.4, 0.3, 0.35])
"""rad"""
FREQUENCY = np.array([0.3, 0.5, 0.7])
"""Hz"""
PHASE = np.array([0.1, 1.0, 2.0])
OFFSET = np.array([0.2, 0.6, -0.9])
"""rad: keeps the 3-link arm away from its singular configurations."""
START_NS = 1_000_000_000_000
"""First stamp, ns (1000 s)."""


def derivative(t: np.ndarray, order: int) -> np.ndarray:
    """Return the ``order``-th time derivative of the motion at times ``t`` (s), shape (N, 3)."""
    omega = 2.0 * np.pi * FREQUENCY
    return AMPLITUDE * omega ** order * np.sin(omega * t[:, None] + PHASE + order * np.pi / 2) + (
        OFFSET if order == 0 else 0.0)


def stamps(rate_hz: float, count: int, rng, jitter: float = 0.2,
           start_ns: int = START_NS) -> np.ndarray:
    """Stamps (ns) from ``start_ns`` at ``rate_hz``, jittered by +-``jitter`` periods."""
    period_ns = 1e9 / rate_hz
    offsets = np.arange(count) * period_ns + rng.uniform(-jitter, jitter, count) * period_ns
    return start_ns + np.round(offsets).astype(np.int64)


def _weights(seconds: np.ndarray, degree: int) -> np.ndarray:
    """Rows of the least-squares fit of a degree-``degree`` polynomial in ``seconds``."""
    return np.linalg.pinv(np.vander(seconds, degree + 1, increasing=True))


def error_bounds(window_ns: np.ndarray, with_velocities: bool):
    """
    Bound the velocity and acceleration errors at the window's newest stamp, per joint.

    The estimates are linear in the samples and exact for polynomials of the
    fitted degree, so Taylor's theorem about the newest stamp bounds their
    error by the next two derivatives of the motion (``max|q'''|``,
    ``max|q''''|``). Returns ``(velocity_bound, acceleration_bound)``; the
    velocity bound is 0 when velocities are given.
    """
    tau = (window_ns - window_ns[-1]) * 1e-9
    omega = 2.0 * np.pi * FREQUENCY
    jerk, snap = AMPLITUDE * omega ** 3, AMPLITUDE * omega ** 4
    if with_velocities:
        slope = _weights(tau, 1)[1]
        acceleration = (abs(slope @ tau ** 2) / 2 * jerk
                        + (np.abs(slope) @ np.abs(tau) ** 3) / 6 * snap)
        return np.zeros(3), acceleration
    rows = _weights(tau, 2)
    velocity = (abs(rows[1] @ tau ** 3) / 6 * jerk + (np.abs(rows[1]) @ tau ** 4) / 24 * snap)
    curvature = 2 * rows[2]
    acceleration = (abs(curvature @ tau ** 3) / 6 * jerk
                    + (np.abs(curvature) @ tau ** 4) / 24 * snap)
    return velocity, acceleration
