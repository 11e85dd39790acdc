# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""
The executables' entry points, light enough to be in place before the heavy imports.

``python -m robot_kinematics.ros.entry NODE --ros-args ...`` runs one of
:data:`NODES`. Until the runner takes over the signals, SIGINT and SIGTERM end
the process at once with status 0: nothing is up yet, so nothing is left to
release, and neither a ``KeyboardInterrupt`` traceback from inside an import
nor a death by the signal (which ``ros2 launch`` reports as an error) appears.
"""

import importlib
import os
import pathlib
import re
import signal
import sys
import sysconfig

RESTARTED = 'ROBOT_KINEMATICS_WHEEL_ENVIRONMENT'
"""Set in a process :func:`use_wheel_environment` restarted, so that it restarts once."""

NODES = ('ik_service_node', 'trajectory_node', 'dynamics_node', 'description_node')


def exit_quietly(number=None, frame=None) -> None:
    """Leave at once with status 0: a stop requested before anything is up."""
    os._exit(0)


def quiet_start_up() -> None:
    """Make SIGINT and SIGTERM end the process quietly until the runner installs its own."""
    for number in (signal.SIGINT, signal.SIGTERM):
        signal.signal(number, exit_quietly)


def wheel_environment(environ: dict) -> dict | None:
    """
    Return the environment the ROS wheels of this Python need, or None if ``environ`` is it.

    The wheels' start-up (``ros_wheels_bootstrapper``) puts their libraries on
    ``LD_LIBRARY_PATH`` and restarts Python, once per environment: a node
    started by a ``ros2`` of another prefix inherits that prefix's finished
    start-up, without this environment's ``lib/`` (where robot_kinematics_msgs
    is). Where one of its library folders is missing they all go first, and
    ``PYTHONPATH`` folders of another Python version (a sourced ``/opt/ros``)
    are dropped; the venv's own start-up (every folder there) is left alone. Outside a pip
    environment (a colcon or apt install, whose setup files set the paths)
    nothing changes.
    """
    if 'ros_wheels_bootstrapper' not in sys.modules:
        return None
    site_packages = pathlib.Path(sysconfig.get_paths()['purelib'])
    ours = [str(pathlib.Path(sys.prefix) / 'lib')] + sorted(
        str(folder) for folder in site_packages.glob('ros_*.libs'))
    have = [part for part in environ.get('LD_LIBRARY_PATH', '').split(os.pathsep) if part]
    version = f'python{sys.version_info.major}.{sys.version_info.minor}'
    python_path = [part for part in environ.get('PYTHONPATH', '').split(os.pathsep) if part]
    foreign = [part for part in python_path
               if re.search(r'python\d+\.\d+', part) and version not in part]
    if set(ours) <= set(have) and not foreign:
        return None
    changed = dict(environ, LD_LIBRARY_PATH=os.pathsep.join(
        ours + [part for part in have if part not in ours]))
    kept = [part for part in python_path if part not in foreign]
    if kept:
        changed['PYTHONPATH'] = os.pathsep.join(kept)
    else:
        changed.pop('PYTHONPATH', None)
    return changed


def use_wheel_environment() -> None:
    """Restart this process in :func:`wheel_environment` when it is not in it already."""
    changed = wheel_environment(os.environ)
    if changed is not None and RESTARTED not in os.environ:
        os.execve(sys.executable, sys.orig_argv, {**changed, RESTARTED: '1'})


def run(name: str, args=None) -> int:
    """Import node ``name`` and run it until shutdown; return the exit status."""
    quiet_start_up()
    use_wheel_environment()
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
