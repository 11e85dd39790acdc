# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""
Point the ros-jazzy wheels' exported CMake files at this virtual environment.

The wheels were built under ``/opt/python/cp311-cp311``; their exported CMake
targets still name that prefix's Python include directory and site-packages,
which exist on no user's machine, so building an interface package against
them fails. This rewrites those references, in the virtual environment's own
files only, to the running interpreter's include directory and site-packages.
Idempotent: a second run finds nothing to change.

Run it with the virtual environment's Python.
"""

import pathlib
import sys
import sysconfig

BUILD_PREFIX = '/opt/python/cp311-cp311'


def replacements() -> list[tuple[str, str]]:
    """Longest build-time path first, so a prefix never shadows a longer match."""
    site_packages = sysconfig.get_path('purelib')
    return [
        (f'{BUILD_PREFIX}/lib/python3.11/site-packages', site_packages),
        (f'{BUILD_PREFIX}/include/python3.11', sysconfig.get_path('include')),
    ]


def main() -> int:
    if sys.prefix == sys.base_prefix:
        print("fix_wheel_cmake_paths: run me with the virtual environment's python",
              file=sys.stderr)
        return 1
    share = pathlib.Path(sys.prefix) / 'share'
    changed = 0
    for path in share.glob('*/cmake/*.cmake'):
        text = path.read_text()
        if BUILD_PREFIX not in text:
            continue
        for old, new in replacements():
            text = text.replace(old, new)
        path.write_text(text)
        changed += 1
    print(f'fix_wheel_cmake_paths: rewrote {changed} CMake files under {share}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
