# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""
Run nodes until Ctrl-C or SIGTERM, the ros2/demos (jazzy) way, for every executable.

One documented behaviour for all nodes: bad start-up input (an unreadable
params file, a parameter of the wrong type, out of range or not fitting the
others) prints one line naming it and exits with status 1; SIGINT or SIGTERM
at any moment exits 0 without a traceback (before rclpy is up, SIGTERM ends
the process as the signal does by default).
"""

import ctypes
import gc
import signal
import sys

import rclpy
from rclpy.clock import Clock, ClockType
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from robot_kinematics.core.validation import shorten

ERROR_LENGTH = 300
"""Characters of an error that a start-up failure prints."""


def run(*node_classes, args=None, program: str = 'robot-kinematics') -> int:
    """Initialise rclpy with ``args``, spin one node of each class together, shut down cleanly."""
    nodes, status, initialised = [], 0, False
    try:
        signal.signal(signal.SIGINT, signal.default_int_handler)
        rclpy.init(args=args)
        initialised = True
        for node_class in node_classes:
            nodes.append(node_class())
        executor = SingleThreadedExecutor()
        for node in nodes:
            executor.add_node(node)
        executor.spin()
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except Exception as error:  # a start-up failure, unless a signal shut the context down
        if not initialised or rclpy.ok():
            print(f'{program}: error: {shorten(str(error), ERROR_LENGTH)}', file=sys.stderr)
            status = 1
    finally:
        for node in nodes:
            try:
                node.destroy_node()
            except Exception:  # the context may be gone already; nothing is left to release
                pass
        rclpy.try_shutdown()
    return status


NAMESAKE_CHECK_PERIOD = 2.0
"""Seconds between two looks at the ROS graph for another node of the same name."""


def watch_namesakes(node) -> None:
    """
    Warn while another node with ``node``'s fully qualified name is up.

    Two nodes of one name answer the same services and publish the same
    topics, so every message arrives twice; ROS 2 does not refuse them.
    """
    state = {'warned': False}

    def look():
        name, namespace = node.get_name(), node.get_namespace()
        count = sum(1 for found in node.get_node_names_and_namespaces()
                    if found == (name, namespace))
        if count > 1 and not state['warned']:
            full = namespace.rstrip('/') + '/' + name
            node.get_logger().warning(
                f'{count} nodes named {full} are running: each publishes the same topics and '
                f'serves the same services, so subscribers get every message {count} times; '
                f'remap one (-r __node:=other_name or -r __ns:=/other)')
        state['warned'] = count > 1

    node.create_timer(NAMESAKE_CHECK_PERIOD, look, clock=Clock(clock_type=ClockType.STEADY_TIME))


def release_memory() -> None:
    """
    Hand freed heap back to the operating system after a large message.

    CPython and glibc keep freed blocks for reuse, so without this a node's RSS
    stays at its peak after one 100,000-point trajectory. ``malloc_trim`` is
    glibc's; elsewhere only the garbage collection runs.
    """
    gc.collect()
    try:
        ctypes.CDLL('libc.so.6').malloc_trim(0)
    except (OSError, AttributeError):
        pass
