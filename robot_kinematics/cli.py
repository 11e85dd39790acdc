# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""
The ``robot-kinematics`` command line: fk, ik, trajectory, torques, max-speed, and more.

Also experiment, urdf, figures, demo and ros.

Angles are radians unless a flag says ``-deg``; tables label their units and
``--json`` prints SI values under self-describing keys (README, "JSON output").
Bad input exits with status 2 and one line on stderr; a pose with no valid
IK solution exits with status 1 (with --json its solutions are still printed).
"""

import argparse
import json
import sys

import numpy as np

from robot_kinematics import paper, report
from robot_kinematics.core.arm3 import ELBOWS
from robot_kinematics.core.dh import forward_kinematics
from robot_kinematics.core.dynamics import joint_torque_terms, TERM_NAMES
from robot_kinematics.core.ik6 import CONFIGURATIONS, IKStatus, rank_by_seed, solve_ik
from robot_kinematics.core.models import SixLinkArm, ThreeLinkArm
from robot_kinematics.core.rotations import pose_matrices, quaternions_from_matrices
from robot_kinematics.core.speed_limit import max_peak_speed, SAMPLES
from robot_kinematics.core.trajectory import PROFILES, straight_line
from robot_kinematics.core.urdf import MAX_DESCRIPTION_LENGTH, six_link_urdf, three_link_urdf


class NoSolution(ValueError):
    """The pose has no valid solution; ``result`` is still printed with --json."""

    def __init__(self, message: str, result):
        super().__init__(message)
        self.result = result


class _Parser(argparse.ArgumentParser):
    """An argument parser whose errors are one line."""

    def error(self, message):
        self.exit(2, f'{self.prog}: error: {message}\n')


LONGEST_WAIT = 86400.0
"""Longest ``--timeout`` accepted, s."""


def _seconds(text: str) -> float:
    """Parse a wait in seconds: finite, > 0 and at most :data:`LONGEST_WAIT`."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f'not a number: {text[:32]!r}') from None
    if not 0.0 < value <= LONGEST_WAIT:
        raise argparse.ArgumentTypeError(f'must be in (0, {LONGEST_WAIT:g}] s, got {text[:32]}')
    return value


def _joints(args, name: str, required: bool = True):
    """Joint angles in rad from ``--<name>`` (rad) or ``--<name>-deg``."""
    radians, degrees = getattr(args, name), getattr(args, f'{name}_deg')
    if radians is not None:
        return np.asarray(radians, dtype=np.float64)
    if degrees is not None:
        return np.radians(degrees)
    if required:
        raise ValueError(f'give --{name.replace("_", "-")} (rad) or '
                         f'--{name.replace("_", "-")}-deg')
    return None


def _add_joint_flags(parser, name: str, count: int, help_text: str):
    group = parser.add_mutually_exclusive_group()
    flag = name.replace('_', '-')
    group.add_argument(f'--{flag}', type=float, nargs=count, metavar='RAD',
                       help=help_text + ', rad')
    group.add_argument(f'--{flag}-deg', type=float, nargs=count, metavar='DEG',
                       help=help_text + ', deg')


def _add_urdf_flags(parser, help_text: str):
    parser.add_argument('--urdf', metavar='FILE', help=help_text)
    parser.add_argument('--base', metavar='LINK', help='base link (default: the root)')
    parser.add_argument('--tip', metavar='LINK', help='tip link (default: the one leaf)')


def _add_pose_line_flags(parser):
    """Add the start and end flags of a 6-joint arm's Cartesian line (with ``--urdf``)."""
    _add_joint_flags(parser, 'start_joints', 6, 'with --urdf: the start configuration')
    parser.add_argument('--end-position', type=float, nargs=3, metavar='M',
                        help='with --urdf: the end tool position, m')
    parser.add_argument('--end-quaternion', type=float, nargs=4, metavar=('X', 'Y', 'Z', 'W'),
                        help='with --urdf: the end orientation')


def _add_line_flags(parser):
    parser.add_argument('--start', type=float, nargs=3, metavar='M', default=paper.LINE_START,
                        help='start point, m (default: the paper P1)')
    parser.add_argument('--end', type=float, nargs=3, metavar='M', default=paper.LINE_END,
                        help='end point, m (default: the paper P2)')
    parser.add_argument('--speed', type=float, default=0.5, help='peak tool speed, m/s')
    parser.add_argument('--period', type=float, default=0.01, help='sample period, s')
    parser.add_argument('--profile', choices=PROFILES, default='quintic')
    parser.add_argument('--elbow', choices=ELBOWS, default='up')


def _arm(args):
    """Read the arm of ``--urdf`` (``--base`` to ``--tip``), else take the paper's 6-link arm."""
    if args.urdf is None:
        return SixLinkArm()
    from robot_kinematics.core.urdf_chain import chain_from_urdf
    return chain_from_urdf(_read_text(args.urdf), args.base, args.tip)


def _read_text(path: str) -> str:
    """Read a description file, one line of error when it cannot be read."""
    try:
        with open(path, encoding='utf-8') as file:
            return file.read(MAX_DESCRIPTION_LENGTH + 1)
    except (OSError, UnicodeDecodeError) as error:
        raise ValueError(f'cannot read {path[:200]!r}: '
                         f'{getattr(error, "strerror", None) or error}') from None


def _chain_of(arm):
    return arm.chain if isinstance(arm, SixLinkArm) else arm


def _fk(args):
    arm = _arm(args)
    q = _joints(args, 'joints')
    if q.shape != (len(arm.joint_names),):
        raise ValueError(f'--joints takes {len(arm.joint_names)} angles for this arm, got '
                         f'{q.size}')
    pose = forward_kinematics(_chain_of(arm), q)
    result = {'position_m': pose[:3, 3].tolist(),
              'quaternion_xyzw': quaternions_from_matrices(pose[:3, :3]).tolist(),
              'matrix': pose.tolist()}
    if args.json:
        return result
    return ('position (m):       ' + ' '.join(f'{v: .9f}' for v in result['position_m'])
            + '\nquaternion (xyzw):  ' + ' '.join(f'{v: .9f}' for v in result['quaternion_xyzw']))


def _ik(args):
    arm = _arm(args)
    if len(arm.joint_names) != 6:
        raise ValueError(f'ik solves 6-joint arms; this chain has {len(arm.joint_names)} joints')
    q_from = _joints(args, 'joints', required=False)
    if q_from is not None and (args.position, args.quaternion) != (None, None):
        raise ValueError('give either --position and --quaternion or --joints / --joints-deg, '
                         'not both')
    if q_from is not None:
        pose = forward_kinematics(_chain_of(arm), q_from)
    elif args.position is not None and args.quaternion is not None:
        pose = pose_matrices(args.position, args.quaternion)
    else:
        raise ValueError('give --position and --quaternion, or --joints / --joints-deg')
    seed = _joints(args, 'seed', required=False)
    solutions = solve_ik(arm, pose, wrap=not args.raw, seed=seed)
    nearest = int(rank_by_seed(solutions, seed)[0]) if seed is not None else None
    if nearest is not None and not solutions.valid[nearest]:
        nearest = None
    labels, how = CONFIGURATIONS, "closed form: the paper's procedure"
    if not isinstance(arm, SixLinkArm):
        from robot_kinematics.core import ik_chain
        labels, how = ik_chain.configurations(arm), ik_chain.method(arm)
    result = {'solutions': report.solution_records(solutions, labels), 'nearest': nearest,
              'joint_names': list(arm.joint_names), 'method': how}
    if not solutions.valid.any():
        reason = IKStatus(solutions.status.max()).name.lower()
        raise NoSolution(f'no valid solution ({reason})', result if args.json else None)
    if args.json:
        return result
    return report.solutions_table(result['solutions'], nearest)


def _inspect(args):
    from robot_kinematics.core import ik_chain
    if args.urdf is None:
        raise ValueError('give --urdf FILE')
    chain = _arm(args)
    geometry = ik_chain.classify(chain)
    result = {'base_link': chain.base_link, 'tip_link': chain.tip_link,
              'joint_names': list(chain.joint_names),
              'lower_rad': [v if np.isfinite(v) else None for v in chain.lower],
              'upper_rad': [v if np.isfinite(v) else None for v in chain.upper],
              'geometry': ('paper_six_link_arm' if ik_chain.as_paper_arm(chain) is not None
                           else geometry.name),
              'method': ik_chain.method(chain),
              'parallel_axes': [[i + 1, j + 1] for i, j in geometry.parallel],
              'intersecting_axes': [[i + 1, j + 1] for i, j in geometry.intersecting]}
    if args.json:
        return result
    rows = [[name, 'continuous' if low is None else f'{np.degrees(low):.3f}',
             'continuous' if high is None else f'{np.degrees(high):.3f}']
            for name, low, high in zip(result['joint_names'], result['lower_rad'],
                                       result['upper_rad'])]
    pairs = {key: ', '.join(f'{i}-{j}' for i, j in result[key]) or 'none'
             for key in ('parallel_axes', 'intersecting_axes')}
    return (f"chain {result['base_link']} -> {result['tip_link']}, {len(rows)} joints\n"
            + report.table(['joint', 'lower (deg)', 'upper (deg)'], rows)
            + f"\ngeometry: {result['geometry']} (parallel axes {pairs['parallel_axes']}; "
            f"intersecting {pairs['intersecting_axes']})\nik: {result['method']}")


def _move(args):
    return straight_line(ThreeLinkArm(), args.start, args.end, args.speed, args.period,
                         args.profile, args.elbow)


def _pose_line(args):
    """Sample the Cartesian line of ``--urdf`` from ``--start-joints`` to the end pose."""
    from robot_kinematics.core.pose_line import pose_line
    chain = _arm(args)
    start = _joints(args, 'start_joints')
    if args.end_position is None or args.end_quaternion is None:
        raise ValueError('with --urdf give --end-position X Y Z and --end-quaternion X Y Z W')
    end = pose_matrices(args.end_position, args.end_quaternion)
    return chain, pose_line(chain, start, end, args.speed, args.period, args.profile)


def _trajectory(args):
    if args.urdf is not None:
        chain, line = _pose_line(args)
        result = {'time_s': line.time.tolist(), 'position_m': line.position.tolist(),
                  'quaternion_xyzw': quaternions_from_matrices(line.rotation).tolist(),
                  'joint_names': list(chain.joint_names), 'q_rad': line.q.tolist(),
                  'qd_rad_s': line.qd.tolist(), 'qdd_rad_s2': line.qdd.tolist()}
        if args.json:
            return result
        header = ['t (s)'] + [f'q{i} (deg)' for i in range(1, 7)]
        rows = [[float(t), *map(float, np.degrees(q))] for t, q in zip(line.time, line.q)]
        return report.table(header, rows, '{:.4f}')
    move = _move(args)
    if args.json:
        return {'time_s': move.time.tolist(), 'position_m': move.position.tolist(),
                'velocity_m_s': move.velocity.tolist(),
                'acceleration_m_s2': move.acceleration.tolist(), 'q_rad': move.q.tolist(),
                'qd_rad_s': move.qd.tolist(), 'qdd_rad_s2': move.qdd.tolist()}
    header = ['t (s)'] + [f'q{i} (deg)' for i in (1, 2, 3)] + [
        f'qd{i} (deg/s)' for i in (1, 2, 3)] + [f'qdd{i} (deg/s2)' for i in (1, 2, 3)]
    rows = [[t, *np.degrees(np.concatenate([q, qd, qdd]))]
            for t, q, qd, qdd in zip(move.time, move.q, move.qd, move.qdd)]
    return report.table(header, [[float(v) for v in row] for row in rows], '{:.4f}')


MAX_STATES_LENGTH = 100_000_000
"""Longest ``--states`` text read, characters (about 100,000 samples of six joints)."""


def _states(args, n_joints: int):
    """Read ``--states`` JSON (``q_rad``, ``qd_rad_s``, ``qdd_rad_s2``, optional ``time_s``)."""
    try:
        if args.states == '-':
            text = sys.stdin.read(MAX_STATES_LENGTH + 1)
        else:
            with open(args.states, encoding='utf-8') as file:
                text = file.read(MAX_STATES_LENGTH + 1)
    except (OSError, UnicodeDecodeError) as error:
        raise ValueError(f'cannot read {args.states[:200]!r}: '
                         f'{getattr(error, "strerror", None) or error}') from None
    if len(text) > MAX_STATES_LENGTH:
        raise ValueError(f'--states holds more than {MAX_STATES_LENGTH} characters')
    try:
        states = json.loads(text)
        arrays = [np.asarray(states[key], dtype=np.float64)
                  for key in ('q_rad', 'qd_rad_s', 'qdd_rad_s2')]
    except (ValueError, KeyError, TypeError) as error:
        raise ValueError(f'--states must be JSON with q_rad, qd_rad_s and qdd_rad_s2 '
                         f'(N x {n_joints} each): {str(error)[:100]}') from None
    return arrays, states.get('time_s')


def _torques(args):
    if args.urdf is not None:
        from robot_kinematics.core.chain_dynamics import chain_torque_terms
        from robot_kinematics.core.urdf_chain import chain_inertia_from_urdf
        if args.states is None:
            raise ValueError('with --urdf give --states FILE or - (JSON: q_rad, qd_rad_s, '
                             'qdd_rad_s2)')
        model = chain_inertia_from_urdf(_read_text(args.urdf), args.base, args.tip)
        (q, qd, qdd), time = _states(args, model.chain.n_joints)
        terms = chain_torque_terms(model, q, qd, qdd)
        names = model.chain.joint_names
        time = None if time is None else np.asarray(time, dtype=np.float64)
    else:
        move = _move(args)
        terms = joint_torque_terms(ThreeLinkArm(), move.q, move.qd, move.qdd)
        names, time = ThreeLinkArm().joint_names, move.time
    if args.json:
        result = {'joint_names': list(names),
                  'terms_n_m': {name: getattr(terms, name).tolist() for name in TERM_NAMES},
                  'total_n_m': terms.total.tolist()}
        return result if time is None else {'time_s': time.tolist(), **result}
    if not 1 <= args.joint <= len(names):
        raise ValueError(f'--joint must be 1 to {len(names)}')
    if time is None:
        time = np.arange(len(terms.total), dtype=np.float64)
    joint = args.joint - 1
    header = ['t (s)'] + [f'{name} (N m)' for name in TERM_NAMES] + ['total (N m)']
    rows = [[float(t)] + [float(getattr(terms, name)[k, joint]) for name in TERM_NAMES]
            + [float(terms.total[k, joint])] for k, t in enumerate(time)]
    return f'joint {args.joint} torque terms\n' + report.table(header, rows, '{:.4f}')


def _max_speed(args):
    if args.urdf is not None:
        from robot_kinematics.core.speed_limit import max_line_speed
        from robot_kinematics.core.urdf_chain import chain_inertia_from_urdf
        if args.end_position is None or args.end_quaternion is None:
            raise ValueError('with --urdf give --start-joints, --end-position and '
                             '--end-quaternion')
        model = chain_inertia_from_urdf(_read_text(args.urdf), args.base, args.tip)
        limit = max_line_speed(model, _joints(args, 'start_joints'),
                               pose_matrices(args.end_position, args.end_quaternion),
                               args.torque_limits, args.profile, args.samples)
    else:
        limit = max_peak_speed(ThreeLinkArm(), args.start, args.end, args.torque_limits,
                               args.profile, args.elbow, args.samples)
    record = report.speed_limit_record(limit, args.torque_limits, args.profile,
                                       None if args.urdf else args.elbow)
    return record if args.json else report.speed_limit_text(record)


def _urdf(args):
    count = 5 if args.arm == 'six-link' else 3
    if args.lengths is not None and len(args.lengths) != count:
        raise ValueError(f'--lengths of the {args.arm} arm takes {count} numbers, got '
                         f'{len(args.lengths)}')
    if args.arm == 'six-link':
        if (args.masses, args.actuator_inertias, args.gravity) != (None, None, None):
            raise ValueError('--masses, --actuator-inertias and --gravity are for the '
                             'three-link arm (the paper gives the six-link arm no dynamics)')
        lengths = dict(zip(('l1', 'l2', 'l3', 'l4', 'le'), args.lengths or ()))
        return six_link_urdf(SixLinkArm(**lengths)).rstrip('\n')
    arm = ThreeLinkArm()
    return three_link_urdf(ThreeLinkArm(
        lengths=args.lengths or arm.lengths, masses=args.masses or arm.masses,
        actuator_inertias=args.actuator_inertias or arm.actuator_inertias,
        gravity=arm.gravity if args.gravity is None else args.gravity)).rstrip('\n')


def _figures(args):
    from robot_kinematics import figures
    if not args.out:
        raise ValueError('--out needs a folder')
    try:
        written = figures.write_all(args.out)
    except OSError as error:
        raise ValueError(f'cannot write the figures into {args.out[:200]!r}: '
                         f'{error.strerror or error}') from None
    return '\n'.join(str(path) for path in written)


def _experiment(args):
    pose, solutions = paper.table1()
    table1 = {'q_deg': list(paper.TABLE1_Q_DEG), 'T_base_tool': pose.tolist(),
              'solutions': report.solution_records(solutions)}
    torques = paper.joint_torque_peaks(profile=args.profile, elbow=args.elbow)
    if args.json:
        return {'table1': table1, 'joint2_torque_peaks': torques}
    return '\n\n'.join([report.table1_text(table1['solutions']),
                        report.torque_peaks_text(torques, args.profile, args.elbow)])


def build_parser() -> argparse.ArgumentParser:
    """Build the argument parser of ``robot-kinematics``."""
    parser = _Parser(prog='robot-kinematics', description=__doc__.split('\n\n')[0].strip())
    commands = parser.add_subparsers(dest='command', required=True, parser_class=_Parser)

    fk = commands.add_parser('fk', help='tool pose from joint angles (the 6-link arm or '
                             '--urdf)')
    _add_joint_flags(fk, 'joints', '+', 'joint angles')

    ik = commands.add_parser('ik', help="the eight IK solutions of the 6-link arm (the paper's "
                             'four first)')
    ik.add_argument('--position', type=float, nargs=3, metavar='M', help='tool position, m')
    ik.add_argument('--quaternion', type=float, nargs=4, metavar=('X', 'Y', 'Z', 'W'),
                    help='tool orientation, unit quaternion')
    _add_joint_flags(ik, 'joints', 6, 'or the pose of these joint angles')
    _add_joint_flags(ik, 'seed', 6, 'rank the solutions by distance to this configuration')
    ik.add_argument('--raw', action='store_true', help='keep raw branch angles (no wrapping)')
    inspect = commands.add_parser('inspect', help="a URDF chain's joints, limits, axis "
                                  'geometry and IK method')
    for sub in (fk, ik, inspect):
        _add_urdf_flags(sub, "the arm of this URDF (default: the paper's 6-link arm)")

    trajectory = commands.add_parser('trajectory', help='straight-line move of the 3-link arm, '
                                     'or a Cartesian line of a 6-joint --urdf arm')
    _add_line_flags(trajectory)
    _add_urdf_flags(trajectory, 'a 6-joint arm: the line from --start-joints to the end pose, '
                    'orientation slerped')
    _add_pose_line_flags(trajectory)
    torques = commands.add_parser('torques', help='per-term joint torques along the move')
    _add_line_flags(torques)
    _add_urdf_flags(torques, "the arm of this URDF, with its inertials (default: the paper's "
                    '3-link arm along its line)')
    torques.add_argument('--states', metavar='FILE', help='with --urdf: JSON q_rad, qd_rad_s, '
                         "qdd_rad_s2 (N x n), and time_s; '-' reads stdin")
    torques.add_argument('--joint', type=int, default=2,
                         help='joint shown in the table (1-based)')
    max_speed = commands.add_parser('max-speed', help='the fastest straight line within '
                                    'joint torque limits (3-link arm, or --urdf)')
    max_speed.add_argument('--torque-limits', type=float, nargs='+', metavar='NM',
                           required=True, help='largest |torque| of each joint, N m')
    _add_urdf_flags(max_speed, 'a 6-joint arm with inertials: its Cartesian line from '
                    '--start-joints to the end pose')
    _add_pose_line_flags(max_speed)
    for flag, default in (('--start', paper.LINE_START), ('--end', paper.LINE_END)):
        max_speed.add_argument(flag, type=float, nargs=3, metavar='M', default=default,
                               help=f"{flag[2:]} point, m (default: the paper's)")
    max_speed.add_argument('--profile', choices=PROFILES, default='quintic')
    max_speed.add_argument('--elbow', choices=ELBOWS, default='up')
    max_speed.add_argument('--samples', type=int, default=SAMPLES,
                           help='steps of normalised time checked (odd: none on a profile corner)')
    experiment = commands.add_parser('experiment', help="the paper's Table 1 and joint-2 torques")
    experiment.add_argument('--profile', choices=PROFILES, default='quintic')
    experiment.add_argument('--elbow', choices=ELBOWS, default='up')
    for sub in (fk, ik, inspect, trajectory, torques, max_speed, experiment):
        sub.add_argument('--json', action='store_true', help='machine-readable output')

    urdf = commands.add_parser('urdf', help="an arm's URDF (robot_description) on stdout")
    urdf.add_argument('arm', choices=('six-link', 'three-link'))
    urdf.add_argument('--lengths', type=float, nargs='+', metavar='M',
                      help='six-link: l1 l2 l3 l4 le; three-link: l1 l2 l3 (m)')
    urdf.add_argument('--masses', type=float, nargs=3, metavar='KG',
                      help='three-link: point masses m1 m2 m3, kg')
    urdf.add_argument('--actuator-inertias', type=float, nargs=3, metavar='KG_M2',
                      help='three-link: Ia1 Ia2 Ia3 reflected to the joints, kg m^2')
    urdf.add_argument('--gravity', type=float, metavar='M_S2',
                      help='three-link: gravity along -z, m/s^2')
    figures = commands.add_parser('figures', help="the paper's figures as PNG files")
    figures.add_argument('--out', default='figures', help='folder to write (made if missing)')

    commands.add_parser('demo', help='the experiment through the four nodes over DDS, and the '
                        'figures')
    ros = commands.add_parser('ros', help='talk to the running nodes (no ros2cli needed)')
    ros_commands = ros.add_subparsers(dest='ros_command', required=True, parser_class=_Parser)
    solve = ros_commands.add_parser('solve', help='call solve_ik and print the eight solutions')
    solve.add_argument('--position', type=float, nargs=3, metavar='M', required=True)
    solve.add_argument('--quaternion', type=float, nargs=4, metavar=('X', 'Y', 'Z', 'W'),
                       required=True)
    solve.add_argument('--frame', default='base_link', help='frame_id of the pose')
    _add_joint_flags(solve, 'seed', 6, 'rank the solutions by distance to this configuration')
    echo = ros_commands.add_parser('echo-torques', help='print joint_torques as a table')
    echo.add_argument('--joint', type=int, choices=(1, 2, 3), default=2)
    echo.add_argument('--count', type=int, default=0, help='stop after this many (0: never)')
    ros_commands.add_parser('up', help='run the four nodes in one process; ROS arguments '
                            'follow --ros-args, e.g. --ros-args --params-file FILE')
    for sub in (solve, echo):
        sub.add_argument('--timeout', type=_seconds, default=10.0,
                         help=f'seconds to wait, (0, {LONGEST_WAIT:g}]')
        sub.add_argument('--json', action='store_true', help='machine-readable output')
    return parser


def _ros(args):
    from robot_kinematics.ros import client as ros_client, commands
    try:
        if args.ros_command == 'solve':
            result, message, status = commands.solve(
                args.position, args.quaternion, args.frame,
                _joints(args, 'seed', required=False), args.timeout, args.json)
        elif args.ros_command == 'echo-torques':
            result, message, status = commands.echo_torques(args.joint, args.count,
                                                            args.timeout, args.json)
        else:  # the runner prints its own one-line errors
            sys.exit(commands.up(args.ros_arguments))
    except ros_client.Timeout as error:
        raise ValueError(str(error)) from None
    if status:
        raise NoSolution(message, result)
    return result


def _demo(args):
    from robot_kinematics.ros import demo
    status = demo.run()
    if status:
        raise NoSolution('the demo did not complete', None)


COMMANDS = {'fk': _fk, 'ik': _ik, 'inspect': _inspect, 'trajectory': _trajectory,
            'torques': _torques, 'max-speed': _max_speed, 'experiment': _experiment, 'urdf': _urdf,
            'figures': _figures, 'demo': _demo, 'ros': _ros}


def main(argv=None) -> int:
    """Run ``robot-kinematics``; return the exit status."""
    argv = list(sys.argv[1:] if argv is None else argv)
    ros_arguments = []
    if '--ros-args' in argv:
        argv, ros_arguments = argv[:argv.index('--ros-args')], argv[argv.index('--ros-args') + 1:]
    args = build_parser().parse_args(argv)
    args.ros_arguments = ros_arguments
    status = 0
    try:
        result = COMMANDS[args.command](args)
    except NoSolution as error:
        print(f'robot-kinematics {args.command}: {error}', file=sys.stderr)
        result, status = error.result, 1
    except ValueError as error:
        print(f'robot-kinematics {args.command}: error: {error}', file=sys.stderr)
        return 2
    if result is None:
        return status
    try:
        print(json.dumps(result) if getattr(args, 'json', False) else result)
    except BrokenPipeError:
        sys.stderr.close()  # the reader (head, less) left early; that is not an error
    return status


if __name__ == '__main__':
    sys.exit(main())
