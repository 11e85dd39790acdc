# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""The rclpy nodes: parameters, messages and validation; every formula is in the core."""
