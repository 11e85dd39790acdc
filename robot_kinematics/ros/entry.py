# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""
The executables' entry points, light enough to be in place before the heavy imports.

``python -m robot_kinematics.ros.entry NODE --ros-args ...`` runs one of
:data:`NODES`. Until rclpy is initialised, SIGINT ends the process as SIGTERM
does (by the signal, without a ``KeyboardInterrupt`` traceback from inside an
import).
"""

import importlib
import signal
import sys

NODES = ('ik_service_node', 'trajectory_node', 'dynamics_node', 'description_node')


def run(name: str, args=None) -> int:
    """Import node ``name`` and run it until shutdown; return the exit status."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)
    module = importlib.import_module(f'robot_kinematics.ros.nodes.{name}')
    return module.main(args)


def ik_service_node() -> int:
    """Run ``ik_service_node``."""
    return run('ik_service_node')


def trajectory_node() -> int:
    """Run ``trajectory_node``."""
    return run('trajectory_node')


def dynamics_node() -> int:
    """Run ``dynamics_node``."""
    return run('dynamics_node')


def description_node() -> int:
    """Run ``description_node``."""
    return run('description_node')


if __name__ == '__main__':
    if len(sys.argv) < 2 or sys.argv[1] not in NODES:
        sys.exit(f'usage: python -m robot_kinematics.ros.entry {{{"|".join(NODES)}}} '
                 f'[--ros-args ...]')
    sys.exit(run(sys.argv[1], [sys.argv[0]] + sys.argv[2:]))
