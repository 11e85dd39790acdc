# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""The quality-of-service profiles the nodes share, so publishers and subscribers match."""

from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

LATCHED = QoSProfile(depth=1, history=HistoryPolicy.KEEP_LAST,
                     reliability=ReliabilityPolicy.RELIABLE,
                     durability=DurabilityPolicy.TRANSIENT_LOCAL)
"""Reliable, transient local: a late subscriber still gets the last message."""

STREAM = QoSProfile(depth=5000, history=HistoryPolicy.KEEP_LAST,
                    reliability=ReliabilityPolicy.RELIABLE,
                    durability=DurabilityPolicy.TRANSIENT_LOCAL)
"""Reliable and transient local with a deep history: a trajectory's points published at
once are not lost, even by a subscriber whose discovery completes just after; volatile
subscribers (``ros2 topic echo`` by default) match too and get only what follows."""
