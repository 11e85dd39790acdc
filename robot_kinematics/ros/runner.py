# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""Spin nodes until Ctrl-C or SIGTERM, the ros2/demos (jazzy) way."""

import rclpy
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor


def run(*node_classes, args=None) -> int:
    """Initialise rclpy with ``args``, spin one node of each class together, shut down cleanly."""
    rclpy.init(args=args)
    nodes = [node_class() for node_class in node_classes]
    executor = SingleThreadedExecutor()
    for node in nodes:
        executor.add_node(node)
    try:
        executor.spin()
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        for node in nodes:
            node.destroy_node()
        rclpy.try_shutdown()
    return 0
