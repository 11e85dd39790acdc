# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""
Make the virtual environment an ament prefix for robot_kinematics, as colcon's install is.

An editable pip install puts the package on ``sys.path`` and its console
scripts in ``bin/``, but not the files ros2cli looks for under a prefix of
``AMENT_PREFIX_PATH``: the resource-index marker
(``share/ament_index/resource_index/packages/robot_kinematics``),
``share/robot_kinematics/`` (package.xml, config, launch, msg_examples, urdf, rviz) and
``lib/robot_kinematics/<executable>``. This links them to the source tree and
to ``bin/``, so that ``ros2 pkg prefix``, ``ros2 run`` and ``ros2 launch`` find
the package with ``AMENT_PREFIX_PATH=.venv``. Idempotent.

Run it with the virtual environment's Python.
"""

import pathlib
import sys

PACKAGE = 'robot_kinematics'
SHARED = ('package.xml', 'config', 'launch', 'msg_examples', 'urdf', 'rviz')
EXECUTABLES = ('ik_service_node', 'trajectory_node', 'dynamics_node', 'description_node',
               'robot-kinematics')


def link(path: pathlib.Path, target: pathlib.Path) -> None:
    """Make ``path`` a symbolic link to ``target``, replacing what was there."""
    if path.is_symlink() or path.is_file():
        path.unlink()
    path.parent.mkdir(parents=True, exist_ok=True)
    path.symlink_to(target)


def main() -> int:
    prefix, source = pathlib.Path(sys.prefix), pathlib.Path(__file__).resolve().parents[1]
    marker = prefix / 'share' / 'ament_index' / 'resource_index' / 'packages' / PACKAGE
    marker.parent.mkdir(parents=True, exist_ok=True)
    marker.write_text('')
    for name in SHARED:
        link(prefix / 'share' / PACKAGE / name, source / name)
    for name in EXECUTABLES:
        if not (prefix / 'bin' / name).is_file():
            sys.exit(f'install_ament_layout: {prefix / "bin" / name} is missing; install the '
                     f'package first')
        link(prefix / 'lib' / PACKAGE / name, prefix / 'bin' / name)
    print(f'install_ament_layout: {prefix} is an ament prefix for {PACKAGE}', file=sys.stderr)
    return 0


if __name__ == '__main__':
    sys.exit(main())
