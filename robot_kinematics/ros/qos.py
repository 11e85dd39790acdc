# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""
The quality-of-service profiles the nodes share, so publishers and subscribers match.

README, "Topics and QoS", lists which topic uses which, with the matching
``ros2 topic echo`` flags.
"""

from rclpy.event_handler import PublisherEventCallbacks, SubscriptionEventCallbacks
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

LATCHED = QoSProfile(depth=1, history=HistoryPolicy.KEEP_LAST,
                     reliability=ReliabilityPolicy.RELIABLE,
                     durability=DurabilityPolicy.TRANSIENT_LOCAL)
"""Reliable, transient local, depth 1: the current state, which a late subscriber gets too."""

VOLATILE = QoSProfile(depth=10, history=HistoryPolicy.KEEP_LAST,
                      reliability=ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.VOLATILE)
"""rclpy's and rclcpp's default (reliable, volatile, depth 10): what a plain publisher offers."""

STREAM = QoSProfile(depth=100, history=HistoryPolicy.KEEP_LAST,
                    reliability=ReliabilityPolicy.RELIABLE,
                    durability=DurabilityPolicy.VOLATILE)
"""A live signal: reliable and volatile, so a late subscriber gets nothing old; depth 100
absorbs a burst of points published at once."""

SERVICE = QoSProfile(depth=100, history=HistoryPolicy.KEEP_ALL,
                     reliability=ReliabilityPolicy.RELIABLE,
                     durability=DurabilityPolicy.VOLATILE)
"""``solve_ik``, server and this project's clients: reliable and keep-all, so that requests and
responses of many concurrent clients wait instead of being dropped: a keep-last history drops
responses under several clients (``make stress`` counts them; docs/benchmarks.md)."""

QUIET = PublisherEventCallbacks(use_default_callbacks=False)
"""Event callbacks for the dynamics node's publishers: none. rclpy otherwise gives every
publisher two default handlers (incompatible QoS and type warnings, which the subscriber's
side logs as well), each one more entity for the executor to wait on at every message."""

QUIET_SUBSCRIPTION = SubscriptionEventCallbacks(use_default_callbacks=False)
"""The same for the dynamics node's subscriptions: a publisher whose QoS does not match still
logs the warning on its own side."""
