# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""
The ``robot-kinematics`` command line: fk, ik, trajectory, torques, experiment.

Angles are radians unless a flag says ``-deg``; tables label their units and
``--json`` prints SI values under self-describing keys (README, "JSON output").
Bad input exits with status 2 and one line on stderr; a pose with no valid
IK solution exits with status 1 (with --json its solutions are still printed).
"""

import argparse
import json
import sys

import numpy as np

from robot_kinematics import paper
from robot_kinematics.core.dh import forward_kinematics
from robot_kinematics.core.dynamics import joint_torque_terms, TERM_NAMES
from robot_kinematics.core.ik6 import CONFIGURATIONS, IKStatus, rank_by_seed, solve_ik
from robot_kinematics.core.models import SixLinkArm, ThreeLinkArm
from robot_kinematics.core.rotations import pose_matrices, quaternions_from_matrices
from robot_kinematics.core.trajectory import PROFILES, straight_line


class NoSolution(ValueError):
    """The pose has no valid solution; ``result`` is still printed with --json."""

    def __init__(self, message: str, result):
        super().__init__(message)
        self.result = result


class _Parser(argparse.ArgumentParser):
    """An argument parser whose errors are one line."""

    def error(self, message):
        self.exit(2, f'{self.prog}: error: {message}\n')


def _joints(args, name: str, required: bool = True):
    """Joint angles in rad from ``--<name>`` (rad) or ``--<name>-deg``."""
    radians, degrees = getattr(args, name), getattr(args, f'{name}_deg')
    if radians is not None:
        return np.asarray(radians, dtype=np.float64)
    if degrees is not None:
        return np.radians(degrees)
    if required:
        raise ValueError(f'give --{name} (rad) or --{name}-deg')
    return None


def _add_joint_flags(parser, name: str, count: int, help_text: str):
    group = parser.add_mutually_exclusive_group()
    group.add_argument(f'--{name}', type=float, nargs=count, metavar='RAD', help=help_text + ', rad')
    group.add_argument(f'--{name}-deg', type=float, nargs=count, metavar='DEG',
                       help=help_text + ', deg')


def _add_line_flags(parser):
    parser.add_argument('--start', type=float, nargs=3, metavar='M', default=paper.LINE_START,
                        help='start point, m (default: the paper P1)')
    parser.add_argument('--end', type=float, nargs=3, metavar='M', default=paper.LINE_END,
                        help='end point, m (default: the paper P2)')
    parser.add_argument('--speed', type=float, default=0.5, help='peak tool speed, m/s')
    parser.add_argument('--period', type=float, default=0.01, help='sample period, s')
    parser.add_argument('--profile', choices=PROFILES, default='quintic')
    parser.add_argument('--elbow', choices=('up', 'down'), default='up')


def _table(header: list[str], rows: list[list], floats: str = '{:.6f}') -> str:
    """Columns right-aligned to their widest cell, the first one left-aligned."""
    cells = [header] + [[floats.format(v) if isinstance(v, float) else str(v) for v in row]
                        for row in rows]
    widths = [max(len(row[i]) for row in cells) for i in range(len(header))]
    return '\n'.join('  '.join([row[0].ljust(widths[0])]
                               + [c.rjust(w) for c, w in zip(row[1:], widths[1:])])
                     for row in cells)


def _fk(args):
    pose = forward_kinematics(SixLinkArm().chain, _joints(args, 'joints'))
    result = {'position_m': pose[:3, 3].tolist(),
              'quaternion_xyzw': quaternions_from_matrices(pose[:3, :3]).tolist(),
              'matrix': pose.tolist()}
    if args.json:
        return result
    return ('position (m):       ' + ' '.join(f'{v: .9f}' for v in result['position_m'])
            + '\nquaternion (xyzw):  ' + ' '.join(f'{v: .9f}' for v in result['quaternion_xyzw']))


def _ik(args):
    arm = SixLinkArm()
    q_from = _joints(args, 'joints', required=False)
    if q_from is not None:
        pose = forward_kinematics(arm.chain, q_from)
    elif args.position is not None and args.quaternion is not None:
        pose = pose_matrices(args.position, args.quaternion)
    else:
        raise ValueError('give --position and --quaternion, or --joints / --joints-deg')
    solutions = solve_ik(arm, pose, wrap=not args.raw, wrist_flip=args.wrist_flip)
    seed = _joints(args, 'seed', required=False)
    nearest = int(rank_by_seed(solutions, seed)[0]) if seed is not None else None
    if nearest is not None and not solutions.valid[nearest]:
        nearest = None
    result = {'solutions': [
        {'configuration': label, 'q_rad': solutions.q[i].tolist(),
         'valid': bool(solutions.valid[i]), 'status': IKStatus(solutions.status[i]).name,
         'position_error_m': float(solutions.position_error[i]),
         'orientation_error_rad': float(solutions.orientation_error[i])}
        for i, label in enumerate(CONFIGURATIONS)], 'nearest': nearest}
    if not solutions.valid.any():
        reason = IKStatus(solutions.status.max()).name.lower()
        raise NoSolution(f'no valid solution ({reason})', result if args.json else None)
    if args.json:
        return result
    return _solutions_table(result)


def _solutions_table(result) -> str:
    header = ['configuration'] + [f'theta{i} (deg)' for i in range(1, 7)] + [
        'status', 'pos err (m)', 'rot err (rad)']
    rows = [[s['configuration']] + [f'{v:.6f}' for v in np.degrees(s['q_rad'])]
            + [s['status'], f"{s['position_error_m']:.2e}", f"{s['orientation_error_rad']:.2e}"]
            for s in result['solutions']]
    text = _table(header, rows)
    if result.get('nearest') is not None:
        text += f"\nnearest to the seed: {CONFIGURATIONS[result['nearest']]}"
    return text


def _move(args):
    return straight_line(ThreeLinkArm(), args.start, args.end, args.speed, args.period,
                         args.profile, args.elbow)


def _trajectory(args):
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
    return _table(header, [[float(v) for v in row] for row in rows], '{:.4f}')


def _torques(args):
    move = _move(args)
    terms = joint_torque_terms(ThreeLinkArm(), move.q, move.qd, move.qdd)
    if args.json:
        return {'time_s': move.time.tolist(), 'joint_names': list(ThreeLinkArm().joint_names),
                'terms_n_m': {name: getattr(terms, name).tolist() for name in TERM_NAMES},
                'total_n_m': terms.total.tolist()}
    joint = args.joint - 1
    header = ['t (s)'] + [f'{name} (N m)' for name in TERM_NAMES] + ['total (N m)']
    rows = [[float(t)] + [float(getattr(terms, name)[k, joint]) for name in TERM_NAMES]
            + [float(terms.total[k, joint])] for k, t in enumerate(move.time)]
    return f'joint {args.joint} torque terms\n' + _table(header, rows, '{:.4f}')


def _experiment(args):
    pose, solutions = paper.table1()
    table1 = {'q_deg': list(paper.TABLE1_Q_DEG), 'T_base_tool': pose.tolist(), 'solutions': [
        {'configuration': label, 'q_rad': solutions.q[i].tolist(),
         'valid': bool(solutions.valid[i]), 'status': IKStatus(solutions.status[i]).name,
         'position_error_m': float(solutions.position_error[i]),
         'orientation_error_rad': float(solutions.orientation_error[i])}
        for i, label in enumerate(CONFIGURATIONS)]}
    torques = paper.joint_torque_peaks(profile=args.profile, elbow=args.elbow)
    if args.json:
        return {'table1': table1, 'joint2_torque_peaks': torques}
    q_text = ', '.join(f'{v:g}' for v in paper.TABLE1_Q_DEG)
    arm = SixLinkArm()
    lines = [f'Table 1: the four IK solutions of the 6-link arm for ({q_text}) deg',
             f'(l1={arm.l1} l2={arm.l2} l3={arm.l3} l4={arm.l4} le={arm.le} m, double precision)',
             _solutions_table(table1), '',
             f'Joint 2 torque terms on the straight line {paper.LINE_START} -> {paper.LINE_END} m '
             f'({args.profile} profile, elbow {args.elbow}): peak |tau| in N m']
    low, high = torques[0], torques[-1]
    header = ['term'] + [f"{t['peak_speed']:g} m/s" for t in torques] + ['ratio']
    rows = [[name] + [f"{t['peaks'][name]:.4f}" for t in torques]
            + [f"{high['peaks'][name] / low['peaks'][name]:.6f}"]
            for name in list(TERM_NAMES) + ['total']]
    lines.append(_table(header, rows))
    lines.append('durations: ' + ', '.join(f"{t['duration']:.4f} s at {t['peak_speed']:g} m/s"
                                           for t in torques))
    return '\n'.join(lines)


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of ``robot-kinematics``."""
    parser = _Parser(prog='robot-kinematics', description=__doc__.split('\n\n')[0].strip())
    commands = parser.add_subparsers(dest='command', required=True, parser_class=_Parser)

    fk = commands.add_parser('fk', help='tool pose of the 6-link arm from joint angles')
    _add_joint_flags(fk, 'joints', 6, 'joint angles')

    ik = commands.add_parser('ik', help='the four IK solutions of the 6-link arm')
    ik.add_argument('--position', type=float, nargs=3, metavar='M', help='tool position, m')
    ik.add_argument('--quaternion', type=float, nargs=4, metavar=('X', 'Y', 'Z', 'W'),
                    help='tool orientation, unit quaternion')
    _add_joint_flags(ik, 'joints', 6, 'or the pose of these joint angles')
    _add_joint_flags(ik, 'seed', 6, 'rank the solutions by distance to this configuration')
    ik.add_argument('--raw', action='store_true', help='keep raw branch angles (no wrapping)')
    ik.add_argument('--wrist-flip', action='store_true',
                    help='the four wrist-flipped solutions (sin theta5 <= 0)')

    trajectory = commands.add_parser('trajectory', help='straight-line move of the 3-link arm')
    _add_line_flags(trajectory)
    torques = commands.add_parser('torques', help='per-term joint torques along the move')
    _add_line_flags(torques)
    torques.add_argument('--joint', type=int, choices=(1, 2, 3), default=2,
                         help='joint shown in the table (1-based)')
    experiment = commands.add_parser('experiment', help="the paper's Table 1 and joint-2 torques")
    experiment.add_argument('--profile', choices=PROFILES, default='quintic')
    experiment.add_argument('--elbow', choices=('up', 'down'), default='up')
    for sub in (fk, ik, trajectory, torques, experiment):
        sub.add_argument('--json', action='store_true', help='machine-readable output')
    return parser


COMMANDS = {'fk': _fk, 'ik': _ik, 'trajectory': _trajectory, 'torques': _torques,
            'experiment': _experiment}


def main(argv=None) -> int:
    """Run ``robot-kinematics``; return the exit status."""
    args = build_parser().parse_args(argv)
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
        print(json.dumps(result) if args.json else result)
    except BrokenPipeError:
        sys.stderr.close()  # the reader (head, less) left early; that is not an error
    return status


if __name__ == '__main__':
    sys.exit(main())
