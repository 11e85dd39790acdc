# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""
Kinematics and dynamics of the Kobayashi-Shimizu-Suganuma (1989) manipulators.

The numerical core is in :mod:`robot_kinematics.core` (NumPy only); the ROS 2
nodes are thin wrappers around it. Units are SI throughout (REP 103).
"""

__version__ = '0.1.0'
