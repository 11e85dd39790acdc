# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""
``trajectory_node``: the 3-link arm's straight-line move as a JointTrajectory.

Publishes ``joint_trajectory`` (positions, velocities, accelerations) and
``tool_path`` (``nav_msgs/Path``), both latched; regenerates and republishes
whenever a parameter changes, and rejects a change that gives no valid move
(keeping the last one). Units: m, m/s, s, rad.
"""

from nav_msgs.msg import Path
from rclpy.node import Node
from robot_kinematics import paper
from robot_kinematics.core.models import ThreeLinkArm
from robot_kinematics.core.trajectory import straight_line
from robot_kinematics.ros import conversions, parameters, runner
from robot_kinematics.ros.qos import LATCHED
from std_msgs.msg import Header
from trajectory_msgs.msg import JointTrajectory

PARAMETERS = {
    'base_frame': ('base_link', 'frame of the tool path'),
    'joint_names': ([f'joint_{i}' for i in range(1, 4)], 'names of joints 1..3'),
    'lengths': (list(ThreeLinkArm().lengths), 'l1 (shoulder height), l2, l3, m'),
    'start': (list(paper.LINE_START), 'start point P1, m, base frame'),
    'end': (list(paper.LINE_END), 'end point P2, m, base frame'),
    'peak_speed': (paper.PEAK_SPEEDS[0], 'highest tool speed, m/s'),
    'profile': ('quintic', 'speed profile: quintic | trapezoid'),
    'period': (0.01, 'sample period, s'),
    'elbow': ('up', 'elbow branch: up (theta3 <= 0) | down'),
}


def build_move(values: dict) -> dict:
    """Build the sampled move of a full parameter set; ValueError when there is none."""
    arm = ThreeLinkArm(lengths=parameters.floats(values['lengths'], 'lengths', 3),
                       joint_names=tuple(values['joint_names']))
    move = straight_line(arm, parameters.floats(values['start'], 'start', 3),
                         parameters.floats(values['end'], 'end', 3), values['peak_speed'],
                         values['period'], values['profile'], values['elbow'])
    return {'move': move, 'frame': values['base_frame'], 'joint_names': arm.joint_names}


class TrajectoryNode(Node):
    """Publishes the move on start-up and after every accepted parameter change."""

    def __init__(self, **kwargs):
        super().__init__('trajectory_node', **kwargs)
        values = parameters.declare(self, PARAMETERS)
        self._trajectory_publisher = self.create_publisher(JointTrajectory, 'joint_trajectory',
                                                           LATCHED)
        self._path_publisher = self.create_publisher(Path, 'tool_path', LATCHED)
        try:
            self._publish(build_move(values))
        except ValueError as error:
            self.get_logger().error(f'no trajectory until the parameters are fixed: {error}')
        parameters.guard(self, PARAMETERS, build_move, self._publish)

    def _publish(self, built: dict) -> None:
        header = Header(stamp=self.get_clock().now().to_msg(), frame_id=built['frame'])
        move = built['move']
        self._trajectory_publisher.publish(
            conversions.trajectory_message(header, built['joint_names'], move))
        self._path_publisher.publish(conversions.path_message(header, move))
        self.get_logger().info(f'published a {len(move.time)}-point trajectory of '
                               f'{move.time[-1]:.3f} s')


def main(args=None):
    """Run ``trajectory_node`` until shutdown."""
    return runner.run(TrajectoryNode, args=args)


if __name__ == '__main__':
    main()
