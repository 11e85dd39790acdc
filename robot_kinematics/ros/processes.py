# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""
Starting and stopping node processes, for the demo, the tests and the benchmarks.

Each process runs in its own process group (session), so that stopping it
ends everything it started: SIGTERM to the group, then SIGKILL if it has not
exited within the grace period.
"""

import os
import pathlib
import signal
import subprocess
import sys

from robot_kinematics.ros.entry import NODES


def params_file() -> str:
    """Find the shipped params file: the installed share directory, else the source tree's."""
    source = pathlib.Path(__file__).resolve().parents[2] / 'config' / 'robot_kinematics.yaml'
    if source.is_file():
        return str(source)
    from ament_index_python.packages import get_package_share_directory
    return str(pathlib.Path(get_package_share_directory('robot_kinematics'))
               / 'config' / 'robot_kinematics.yaml')


def private_domain_id() -> int:
    """Pick a ROS domain id in 1..100 from this process id, to stay apart from others."""
    return 1 + os.getpid() % 100


def isolated_environment(domain_id: int) -> dict:
    """Copy this process's environment onto ``domain_id``, discovery kept to this host."""
    env = dict(os.environ)
    env.update(ROS_DOMAIN_ID=str(domain_id), ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST',
               PYTHONUNBUFFERED='1')
    return env


def start_node(name: str, ros_arguments=(), env=None, log=None) -> subprocess.Popen:
    """Start one of :data:`~robot_kinematics.ros.entry.NODES` in a new process group."""
    if name not in NODES:
        raise ValueError(f'no node {name!r}; the nodes are {NODES}')
    command = [sys.executable, '-m', 'robot_kinematics.ros.entry', name, '--ros-args',
               *ros_arguments]
    return subprocess.Popen(command, env=env, stdin=subprocess.DEVNULL,
                            stdout=log or subprocess.DEVNULL, stderr=subprocess.STDOUT,
                            start_new_session=True)


def stop(process: subprocess.Popen, grace: float = 5.0) -> int:
    """End ``process`` and its group: SIGTERM, then SIGKILL after ``grace`` seconds."""
    for sig, wait in ((signal.SIGTERM, grace), (signal.SIGKILL, grace)):
        if process.poll() is not None:
            break
        try:
            os.killpg(process.pid, sig)
        except ProcessLookupError:
            break
        try:
            process.wait(timeout=wait)
        except subprocess.TimeoutExpired:
            continue
    try:  # children left in the group after the leader exited
        os.killpg(process.pid, signal.SIGKILL)
    except (ProcessLookupError, PermissionError):
        pass
    return process.wait()
