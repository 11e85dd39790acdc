# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""
``dynamics_node``: per-term joint torques of every trajectory point.

Subscribes to ``joint_trajectory``; for each accepted trajectory publishes one
``joint_torques`` (``robot_kinematics_msgs/JointTorques``) message per point
and, per term, a ``sensor_msgs/JointState`` on ``joint_torques/<term>`` with
the torques in ``effort``, stamped at the trajectory's start plus the point's
``time_from_start`` (its receipt time when the header stamp is zero). Units:
rad, rad/s, rad/s^2, N m.
"""

import math
import time

import numpy as np
from rclpy.node import Node
from robot_kinematics.core.dynamics import joint_torque_terms, TERM_NAMES
from robot_kinematics.core.models import ThreeLinkArm
from robot_kinematics.ros import conversions, parameters, runner
from robot_kinematics.ros.qos import LATCHED, STREAM
from robot_kinematics_msgs.msg import JointTorques
from sensor_msgs.msg import JointState
from std_msgs.msg import Header
from trajectory_msgs.msg import JointTrajectory

PAPER = ThreeLinkArm()
PARAMETERS = {
    'joint_names': (list(PAPER.joint_names), 'names of joints 1..3'),
    'lengths': (list(PAPER.lengths), 'l1 (shoulder height), l2, l3, m'),
    'masses': (list(PAPER.masses), 'point masses m1, m2, m3 at the link ends, kg'),
    'actuator_inertias': (list(PAPER.actuator_inertias), 'Ia1, Ia2, Ia3, kg m^2'),
    'gravity': (PAPER.gravity, 'gravity along -z, m/s^2'),
    'playback_rate': (0.0, 'publishing pace: 0 as fast as possible, 1 real time, 2 twice as '
                           'fast, ...'),
}
PLAYBACK_TICK = 0.002
"""Timer period of paced playback, s."""


def build_model(values: dict) -> dict:
    """Build the arm and playback rate of a full parameter set; ValueError when they do not fit."""
    arm = ThreeLinkArm(lengths=parameters.floats(values['lengths'], 'lengths', 3),
                       masses=parameters.floats(values['masses'], 'masses', 3),
                       actuator_inertias=parameters.floats(values['actuator_inertias'],
                                                           'actuator_inertias', 3),
                       gravity=values['gravity'], joint_names=tuple(values['joint_names']))
    if not (math.isfinite(values['playback_rate']) and values['playback_rate'] >= 0.0):
        raise ValueError(f'playback_rate must be a finite number >= 0, '
                         f'got {values["playback_rate"]}')
    return {'arm': arm, 'playback_rate': values['playback_rate']}


class DynamicsNode(Node):
    """Turns each received trajectory into a stream of torque messages."""

    def __init__(self, **kwargs):
        super().__init__('dynamics_node', **kwargs)
        self._model = build_model(parameters.declare(self, PARAMETERS))
        parameters.guard(self, PARAMETERS, build_model, self._use)
        self._torque_publisher = self.create_publisher(JointTorques, 'joint_torques', STREAM)
        self._term_publishers = {name: self.create_publisher(JointState, f'joint_torques/{name}',
                                                             STREAM) for name in TERM_NAMES}
        self._queue, self._times, self._next, self._playback_start = [], np.zeros(0), 0, 0.0
        self._timer = self.create_timer(PLAYBACK_TICK, self._play)
        self._timer.cancel()
        self._subscription = self.create_subscription(JointTrajectory, 'joint_trajectory',
                                                      self._on_trajectory, LATCHED)

    def _use(self, model: dict) -> None:
        self._model = model
        self.get_logger().info(f'dynamics parameters updated: {model}')

    def _on_trajectory(self, trajectory: JointTrajectory) -> None:
        try:
            self._accept(trajectory)
        except ValueError as error:
            self.get_logger().warning(f'rejected a trajectory: {error}')
        except Exception as error:  # a subscription callback must not end the node
            self.get_logger().error(f'failed on a trajectory: {error!r}')

    def _accept(self, trajectory: JointTrajectory) -> None:
        arm = self._model['arm']
        times, q, qd, qdd, derived = conversions.trajectory_arrays(trajectory, arm.joint_names)
        if derived:
            self.get_logger().info('the trajectory has no velocities and accelerations: derived '
                                   'them from the positions by finite differences')
        header = trajectory.header
        if header.stamp.sec == 0 and header.stamp.nanosec == 0:
            header = Header(stamp=self.get_clock().now().to_msg(), frame_id=header.frame_id)
        terms = joint_torque_terms(arm, q, qd, qdd)
        if not np.isfinite(terms.total).all():
            raise ValueError('its torques overflow (velocities or accelerations too large)')
        messages = conversions.torque_messages(header, arm.joint_names, times, terms)
        self._timer.cancel()
        self._queue, self._next, self._times = messages, 0, times
        self.get_logger().info(f'publishing the torques of a {len(times)}-point trajectory')
        if self._model['playback_rate'] == 0.0:
            self._publish_until(len(messages))
        else:
            self._playback_start = time.monotonic()
            self._timer.reset()

    def _play(self) -> None:
        elapsed = (time.monotonic() - self._playback_start) * self._model['playback_rate']
        self._publish_until(int(np.searchsorted(self._times, elapsed, side='right')))
        if self._next >= len(self._queue):
            self._timer.cancel()

    def _publish_until(self, end: int) -> None:
        watched = {name: publisher for name, publisher in self._term_publishers.items()
                   if publisher.get_subscription_count()}
        for message in self._queue[self._next:end]:
            self._torque_publisher.publish(message)
            for name, publisher in watched.items():
                publisher.publish(conversions.joint_state(message.header, message.joint_names,
                                                          efforts=getattr(message, name)))
        self._next = max(self._next, end)


def main(args=None):
    """Run ``dynamics_node`` until shutdown."""
    return runner.run(DynamicsNode, args=args)


if __name__ == '__main__':
    main()
