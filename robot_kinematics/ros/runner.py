# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""
Run nodes until Ctrl-C or SIGTERM, one way for every executable.

One documented behaviour for all nodes: bad start-up input (an unreadable
params file, a parameter of the wrong type, out of range or not fitting the
others) prints one line naming it and exits with status 1; SIGINT or SIGTERM
at any moment, any number of times, exits 0 without a traceback.

rclpy's own signal handlers are left out: they shut the context down from the
first signal and restore the default action while the nodes are still being
destroyed, so that a second SIGINT (a terminal's Ctrl-C reaches a node once
from the terminal and once more from ``ros2 launch``) ended the process by the
signal. Here the first signal only asks the spin loop to stop, later ones are
ignored (to the end of the process), and the loop looks for the request every
:data:`SIGNAL_CHECK_PERIOD`.

The nodes spin in rclpy's C++ ``EventsExecutor`` (``rclpy.experimental``,
jazzy): it dispatches each ready entity from its own callback instead of
rebuilding a wait set of every entity on each wake. An older jazzy rclpy
without it gets the ``SingleThreadedExecutor``, with the same behaviour.
"""

import ctypes
import gc
import inspect
import signal
import sys

import rclpy
from rclpy.clock import Clock, ClockType
from rclpy.executors import ExternalShutdownException
from rclpy.signals import SignalHandlerOptions
try:
    from rclpy.experimental import EventsExecutor as Executor
except ImportError:  # jazzy's rclpy before 7.1.4 (April 2025) has only the wait-set executors
    from rclpy.executors import SingleThreadedExecutor as Executor
from robot_kinematics.core.validation import shorten

ERROR_LENGTH = 300
"""Characters of an error that a start-up failure prints."""

LOG_LENGTH = 500
"""Most characters of an input or an error that one log line quotes."""

SIGNAL_CHECK_PERIOD = 0.1
"""Longest time, s, between two looks for a signal while the executor waits."""

STOP_SIGNALS = (signal.SIGINT, signal.SIGTERM)


def run(*node_classes, args=None, program: str = 'robot-kinematics') -> int:
    """Initialise rclpy with ``args``, spin one node of each class together, shut down cleanly."""
    nodes, status, stop = [], 0, []
    for number in STOP_SIGNALS:
        signal.signal(number, lambda number, frame: stop.append(number))
    try:
        rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
        for node_class in node_classes:
            if not stop:
                nodes.append(node_class())
        executor = Executor()
        for node in nodes:
            executor.add_node(node)
        # What start-up made (modules, types, the nodes) lives as long as the process; frozen,
        # a full collection skips it.
        gc.freeze()
        # Python runs signal handlers only between two slices: the executor's C++ loop
        # holds no GIL and never returns for a signal on its own.
        while not stop and rclpy.ok():
            executor.spin_once(timeout_sec=SIGNAL_CHECK_PERIOD)
    except ExternalShutdownException:
        pass
    except Exception as error:  # a start-up failure, unless a signal asked to stop
        if not stop:
            print(f'{program}: error: {shorten(str(error), ERROR_LENGTH)}', file=sys.stderr)
            status = 1
    finally:
        for node in nodes:
            try:
                node.destroy_node()
            except Exception:  # the context may be gone already; nothing is left to release
                pass
        rclpy.try_shutdown()
        # The process is on its way out. Python's finalisation gives every signal it handles
        # back its default action, under which a late Ctrl-C would still end it by the signal.
        for number in STOP_SIGNALS:
            signal.signal(number, signal.SIG_IGN)
    return status


NAMESAKE_CHECK_PERIOD = 2.0
"""Seconds between two looks at the ROS graph for another node of the same name."""


def watch_namesakes(node) -> 'NamesakeWatch':
    """Warn while another node with ``node``'s fully qualified name is up."""
    return NamesakeWatch(node)


class NamesakeWatch:
    """
    Look for another node of ``node``'s fully qualified name now and then; warn once it appears.

    Two nodes of one name answer the same services and publish the same
    topics, so every message arrives twice; ROS 2 does not refuse them.
    """

    def __init__(self, node):
        self._node, self.warned = node, False
        node.create_timer(NAMESAKE_CHECK_PERIOD, self._look,
                          clock=Clock(clock_type=ClockType.STEADY_TIME))

    def _look(self) -> None:
        name, namespace = self._node.get_name(), self._node.get_namespace()
        count = sum(1 for found in self._node.get_node_names_and_namespaces()
                    if found == (name, namespace))
        if count > 1 and not self.warned:
            full = namespace.rstrip('/') + '/' + name
            self._node.get_logger().warning(
                f'{count} nodes named {full} are running: each publishes the same topics and '
                f'serves the same services, so subscribers get every message {count} times; '
                f'remap one (-r __node:=other_name or -r __ns:=/other)')
        self.warned = count > 1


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


def with_message_info(callback):
    """
    Wrap ``callback(message, info)`` as a subscription callback that any rclpy executor calls.

    rclpy asks for the message info when a callback takes two arguments; the
    SingleThreadedExecutor then passes message and info, while jazzy's
    EventsExecutor (rclpy 7.1) passes the one tuple ``(message, info)``.
    """
    def deliver(*arguments):
        message, info = arguments if len(arguments) == 2 else arguments[0]
        callback(message, info)

    deliver.__signature__ = inspect.signature(callback)
    return deliver


def log_failure(node, what: str, error: Exception) -> None:
    """
    Log an unexpected failure of a callback as an error, and go on: no callback ends a node.

    Quiet once the context is shut down: a signal that stops the node mid-publish makes
    the publish raise, and that is not a failure to report.
    """
    if node.context.ok():
        node.get_logger().error(f'{what} failed: {shorten(repr(error), LOG_LENGTH)}')
