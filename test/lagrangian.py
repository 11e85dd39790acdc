# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""
An independent reference for the 3-link arm's joint torques.

Point-mass positions come from composed rotation matrices (not from the
core's closed forms), velocities from the complex-step derivative, and
``F = d/dt dL/dqd - dL/dq`` from finite differences of ``L = K - P``.
"""

import numpy as np

STEP = 1e-3
STENCIL = (np.array([1.0, -8.0, 8.0, -1.0]) / (12.0 * STEP),
           np.array([-2.0, -1.0, 1.0, 2.0]) * STEP)


def _rz(angle):
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def _pitch(angle):
    """Rotation about -y: positive angles lift the x axis towards +z."""
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, 0, -s], [0, 1, 0], [s, 0, c]])


def mass_positions(arm, q):
    """Elbow (m2) and tool (m3) positions; works for complex ``q``."""
    l1, l2, l3 = arm.lengths
    base = _rz(q[0])
    shoulder = np.array([0.0, 0.0, l1])
    elbow = shoulder + base @ _pitch(q[1]) @ np.array([l2, 0.0, 0.0])
    tool = elbow + base @ _pitch(q[1] + q[2]) @ np.array([l3, 0.0, 0.0])
    return elbow, tool


def lagrangian(arm, q, qd):
    """``L = sum m |v|^2 / 2 + sum Ia qd^2 / 2 - g sum m z``."""
    h = 1e-30
    moving = mass_positions(arm, q + 1j * h * np.asarray(qd))
    velocities = [np.imag(p) / h for p in moving]
    heights = [np.real(p[2]) for p in moving]
    masses = arm.masses[1:]
    kinetic = sum(0.5 * m * v @ v for m, v in zip(masses, velocities))
    kinetic += 0.5 * np.dot(arm.actuator_inertias, np.square(qd))
    return kinetic - arm.gravity * sum(m * z for m, z in zip(masses, heights))


def _momentum(arm, q, qd):
    """``dL/dqd``: L is quadratic in qd, so the central difference is exact."""
    eye = np.eye(3)
    return np.array([(lagrangian(arm, q, qd + e) - lagrangian(arm, q, qd - e)) / 2 for e in eye])


def torques(arm, q, qd, qdd):
    """Generalised forces ``F = d/dt dL/dqd - dL/dq`` (fourth-order differences)."""
    q, qd, qdd = (np.asarray(x, dtype=float) for x in (q, qd, qdd))
    weights, offsets = STENCIL
    rate = sum(w * _momentum(arm, q + t * qd + 0.5 * t * t * qdd, qd + t * qdd)
               for w, t in zip(weights, offsets))
    slope = np.array([sum(w * lagrangian(arm, q + t * e, qd) for w, t in zip(weights, offsets))
                      for e in np.eye(3)])
    return rate - slope
