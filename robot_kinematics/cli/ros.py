# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""``robot-kinematics ros``: call solve_ik, echo joint_torques, or run the four nodes."""

import argparse
import sys

from robot_kinematics.cli import common

HELP = 'talk to the running nodes (no ros2cli needed)'

LONGEST_WAIT = 86400.0
"""Longest ``--timeout`` accepted, s."""


def seconds(text: str) -> float:
    """Parse a wait in seconds: finite, > 0 and at most :data:`LONGEST_WAIT`."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f'not a number: {text[:32]!r}') from None
    if not 0.0 < value <= LONGEST_WAIT:
        raise argparse.ArgumentTypeError(f'must be in (0, {LONGEST_WAIT:g}] s, got {text[:32]}')
    return value


def add_arguments(parser) -> None:
    """Add the three verbs: solve, echo-torques and up."""
    verbs = parser.add_subparsers(dest='ros_command', required=True, parser_class=common.Parser)
    solve = verbs.add_parser('solve', help='call solve_ik and print the eight solutions')
    solve.add_argument('--position', type=float, nargs=3, metavar='M', required=True)
    solve.add_argument('--quaternion', type=float, nargs=4, metavar=('X', 'Y', 'Z', 'W'),
                       required=True)
    solve.add_argument('--frame', default='base_link', help='frame_id of the pose')
    common.add_joint_flags(solve, 'seed', 6,
                           'rank the solutions by distance to this configuration')
    echo = verbs.add_parser('echo-torques', help='print joint_torques as a table')
    echo.add_argument('--joint', type=int, choices=(1, 2, 3), default=2)
    echo.add_argument('--count', type=int, default=0, help='stop after this many (0: never)')
    verbs.add_parser('up', help='run the four nodes in one process; ROS arguments follow '
                     '--ros-args, e.g. --ros-args --params-file FILE')
    for verb in (solve, echo):
        verb.add_argument('--timeout', type=seconds, default=10.0,
                          help=f'seconds to wait, (0, {LONGEST_WAIT:g}]')
        verb.add_argument('--json', action='store_true', help='machine-readable output')


def run(args):
    """Run the verb; ``solve`` gives its table or record, ``echo-torques`` prints as it goes."""
    from robot_kinematics.ros import client as ros_client, commands
    try:
        if args.ros_command == 'solve':
            result, message, status = commands.solve(
                args.position, args.quaternion, args.frame,
                common.joints(args, 'seed', required=False), args.timeout, args.json)
        elif args.ros_command == 'echo-torques':
            result, message, status = commands.echo_torques(args.joint, args.count,
                                                            args.timeout, args.json)
        else:  # the runner prints its own one-line errors
            sys.exit(commands.up(args.ros_arguments))
    except ros_client.Timeout as error:
        raise ValueError(str(error)) from None
    if status:
        raise common.NoSolution(message, result)
    return result


def text(result: str, _args) -> str:
    """Give the table as ``robot_kinematics.ros.commands`` wrote it."""
    return result
