# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""
``ik_service_node``: the ``solve_ik`` service (``robot_kinematics_msgs/srv/SolveIK``).

Answers every request with the eight closed-form solutions of the 6-link arm
(the paper's four first)
or with ``success=false``, an error code and the reason; it never dies on
input. Units: m, rad.
"""

import math

from rclpy.node import Node
from robot_kinematics.core.ik6 import rank_by_seed, solve_ik
from robot_kinematics.core.models import SixLinkArm
from robot_kinematics.core.validation import preview, shorten
from robot_kinematics.ros import conversions, parameters, runner
from robot_kinematics.ros.parameters import Spec
from robot_kinematics.ros.qos import SERVICE
from robot_kinematics_msgs.srv import SolveIK

PARAMETERS = {
    'base_frame': Spec('base_link', 'frame the requested poses must be in (REP 105)'),
    'joint_names': Spec(list(SixLinkArm().joint_names), 'names of joints 1..6',
                        read_only=True),
    'l1': Spec(SixLinkArm.l1, 'shoulder height above the base, m', 0.0, 100.0),
    'l2': Spec(SixLinkArm.l2, 'upper arm length, m (> 0)', 0.0, 100.0),
    'l3': Spec(SixLinkArm.l3, 'forearm length, m (> 0)', 0.0, 100.0),
    'l4': Spec(SixLinkArm.l4, 'joint 4 to the wrist point, m', 0.0, 100.0),
    'le': Spec(SixLinkArm.le, 'wrist point to the tool point, m', 0.0, 100.0),
    'joint_limits_enabled': Spec(False, 'check lower_limits and upper_limits'),
    'lower_limits': Spec([-math.pi] * 6, 'lower joint limits, rad (6 values)'),
    'upper_limits': Spec([math.pi] * 6, 'upper joint limits, rad (6 values)'),
    'wrap_angles': Spec(True, 'wrap angles to (-pi, pi]; false keeps the raw branch values'),
    'max_name_length': parameters.NAME_LENGTH,
}


def build_solver(values: dict) -> dict:
    """Build the arm and options of a full parameter set; ValueError when they do not fit."""
    lower = parameters.floats(values['lower_limits'], 'lower_limits', 6)
    upper = parameters.floats(values['upper_limits'], 'upper_limits', 6)
    limits = {'lower': lower, 'upper': upper} if values['joint_limits_enabled'] else {}
    frame = parameters.frame(values['base_frame'], 'base_frame', values['max_name_length'])
    joint_names = parameters.names(values['joint_names'], 'joint_names', 6,
                                   values['max_name_length'])
    arm = SixLinkArm(l1=values['l1'], l2=values['l2'], l3=values['l3'], l4=values['l4'],
                     le=values['le'], joint_names=joint_names, **limits)
    return {'arm': arm, 'base_frame': frame, 'wrap': values['wrap_angles']}


class IKServiceNode(Node):
    """Serves ``solve_ik``; the solver is rebuilt whenever a parameter changes."""

    def __init__(self, **kwargs):
        super().__init__('ik_service_node', **kwargs)
        self._solver = parameters.manage(self, PARAMETERS, build_solver, self._use)
        self._service = self.create_service(SolveIK, 'solve_ik', self._solve, qos_profile=SERVICE)
        runner.watch_namesakes(self)

    def _use(self, solver: dict) -> None:
        self._solver = solver
        self.get_logger().info(f'solver parameters updated: {solver["arm"]}')

    def _solve(self, request, response):
        try:
            return self._answer(request, response)
        except Exception as error:  # the service must answer every request
            self.get_logger().error(f'solve_ik failed: {shorten(repr(error), 300)}')
            response.success, response.error_code = False, SolveIK.Response.FAILURE
            response.message = f'internal error: {shorten(str(error), 300)}'
            return response

    def _answer(self, request, response):
        solver = self._solver
        arm, frame = solver['arm'], request.pose.header.frame_id
        response.nearest = -1
        if frame not in ('', solver['base_frame']):
            response.error_code = SolveIK.Response.FRAME_TRANSFORM_FAILURE
            response.message = (f'pose is in frame {preview(frame)}; this solver takes poses '
                                f'in {preview(solver["base_frame"])} (it does no tf lookups)')
            return response
        try:
            seed = conversions.seed_positions(request.seed, arm.joint_names)
        except ValueError as error:
            response.error_code = SolveIK.Response.INVALID_ROBOT_STATE
            response.message = f'invalid seed: {error}'
            return response
        try:
            pose = conversions.matrix_from_pose(request.pose)
            solutions = solve_ik(arm, pose, wrap=solver['wrap'], seed=seed)
        except ValueError as error:
            response.error_code = SolveIK.Response.INVALID_GOAL_CONSTRAINTS
            response.message = f'invalid pose: {error}'
            return response
        if seed is not None and solutions.valid.any():
            response.nearest = int(rank_by_seed(solutions, seed)[0])
        conversions.fill_solve_ik_response(response, solutions, arm.joint_names,
                                           request.pose.header)
        return response


def main(args=None) -> int:
    """Run ``ik_service_node`` until shutdown; return the exit status."""
    return runner.run(IKServiceNode, args=args, program='ik_service_node')


if __name__ == '__main__':
    raise SystemExit(main())
