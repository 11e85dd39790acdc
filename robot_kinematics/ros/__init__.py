# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""
Everything that imports rclpy or message types: the ROS boundary.

``nodes/`` holds one thin ``Node`` per executable; ``conversions`` turns
messages into the core's arrays and back; ``qos``, ``parameters`` and
``runner`` are what the nodes share; ``client``, ``commands``, ``demo`` and
``processes`` talk to running nodes. Imports point one way: core <- paper,
report <- ros <- cli.
"""
