# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""
The ``robot-kinematics`` command line: fk, ik, trajectory, torques, max-speed, and more.

One module per subcommand, as ros2cli's verbs: each has ``HELP``,
``add_arguments(parser)``, ``run(args)`` returning data, and ``text(result,
args)`` for people; :func:`main` prints that data, as JSON with ``--json``.
Angles are radians unless a flag says ``-deg``; tables label their units and
``--json`` prints SI values under self-describing keys (docs/cli.md). Bad
input exits with status 2 and one line on stderr; a pose with no valid IK
solution exits with status 1 (with --json its solutions are still printed).
"""

import json
import sys

from robot_kinematics.cli import demo, experiment, figures, fk, ik, inspect, max_speed, ros
from robot_kinematics.cli import torques, trajectory, urdf
from robot_kinematics.cli.common import NoSolution, Parser

COMMANDS = {'fk': fk, 'ik': ik, 'inspect': inspect, 'trajectory': trajectory,
            'torques': torques, 'max-speed': max_speed, 'experiment': experiment, 'urdf': urdf,
            'figures': figures, 'demo': demo, 'ros': ros}
"""Each subcommand's module, in the order ``--help`` lists them."""

WITH_JSON = ('fk', 'ik', 'inspect', 'trajectory', 'torques', 'max-speed', 'experiment')
"""The subcommands that take ``--json`` (``ros solve`` and ``ros echo-torques`` do too)."""


def build_parser() -> Parser:
    """Build the argument parser of ``robot-kinematics``."""
    parser = Parser(prog='robot-kinematics', description=__doc__.split('\n\n')[0].strip())
    commands = parser.add_subparsers(dest='command', required=True, parser_class=Parser)
    for name, module in COMMANDS.items():
        sub = commands.add_parser(name, help=module.HELP)
        module.add_arguments(sub)
        if name in WITH_JSON:
            sub.add_argument('--json', action='store_true', help='machine-readable output')
    return parser


def main(argv=None) -> int:
    """Run ``robot-kinematics``; return the exit status."""
    argv = list(sys.argv[1:] if argv is None else argv)
    ros_arguments = []
    if '--ros-args' in argv:
        argv, ros_arguments = argv[:argv.index('--ros-args')], argv[argv.index('--ros-args') + 1:]
    args = build_parser().parse_args(argv)
    args.ros_arguments = ros_arguments
    module, status = COMMANDS[args.command], 0
    as_json = getattr(args, 'json', False)
    try:
        result = module.run(args)
        output = None if result is None else (
            json.dumps(result) if as_json else module.text(result, args))
    except NoSolution as error:
        print(f'robot-kinematics {args.command}: {error}', file=sys.stderr)
        status = 1
        output = None if error.result is None else (
            json.dumps(error.result) if as_json else error.result)
    except ValueError as error:
        print(f'robot-kinematics {args.command}: error: {error}', file=sys.stderr)
        return 2
    if output is None:
        return status
    try:
        print(output)
    except BrokenPipeError:
        sys.stderr.close()  # the reader (head, less) left early; that is not an error
    return status
