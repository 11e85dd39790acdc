# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""
dynamics_node on a 6-joint arm of its robot_description, over real Fast DDS (issue 17.5).

The UR5e's URDF with a seeded inertial on every link and a payload beyond the
tool (``test_chain_dynamics.with_inertials``) goes to a node of its own; a
trajectory's profile must be Pinocchio's split, term by term, and live
``joint_states`` (names shuffled, an extra joint) must give Pinocchio's gravity.
"""

from array import array

import numpy as np
import pinocchio
import pytest
from robot_kinematics.ros import client as ros_client
from robot_kinematics.ros.conversions import duration_from_seconds, profile_terms
from robot_kinematics.ros.conversions import time_from_nanoseconds
from robot_kinematics.ros.qos import LATCHED, STREAM, VOLATILE
from robot_kinematics_msgs.msg import JointTorqueProfile
from sensor_msgs.msg import JointState
from std_msgs.msg import Header, String
from test_chain_dynamics import with_inertials
from test_urdf import configuration
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

TIMEOUT = 30.0
NAMES = [f'joint_{k}' for k in range(1, 7)]
POINTS = 40


@pytest.fixture(scope='module')
def arm(launch, client_node):
    """Start a dynamics node in /ur, give it the UR5e with inertials; yield it and Pinocchio's."""
    text = with_inertials('ur5e', 5)
    node = launch('dynamics_node', '-r', '__node:=ur_dynamics', '-r', '__ns:=/ur',
                  alias='ur_dynamics')
    publisher = client_node.create_publisher(String, '/ur/robot_description', LATCHED)
    publisher.publish(String(data=text))
    ros_client.wait_until(client_node, lambda: 'a chain of 6 joints' in node.log_path.read_text(),
                          TIMEOUT, 'the dynamics node to take the UR5e')
    model = pinocchio.buildModelFromXML(text)
    model.gravity.linear = np.array([0.0, 0.0, -9.80665])
    yield node, model
    client_node.destroy_publisher(publisher)


def motion(t):
    """Give a smooth move of the six joints: q, qd, qdd at times t (N,), rad, rad/s, rad/s^2."""
    amplitude, rate = np.linspace(0.3, 0.8, 6), np.linspace(1.0, 2.0, 6)
    phase = np.outer(t, rate)
    return (0.2 + amplitude * np.sin(phase), amplitude * rate * np.cos(phase),
            -amplitude * rate ** 2 * np.sin(phase))


def test_a_trajectory_of_a_six_joint_arm_is_pinocchios_split(client_node, arm):
    node, model = arm
    data = model.createData()
    times = np.linspace(0.0, 2.0, POINTS)
    q, qd, qdd = motion(times)
    profiles = []
    subscription = client_node.create_subscription(JointTorqueProfile, '/ur/joint_torque_profile',
                                                   profiles.append, LATCHED)
    publisher = client_node.create_publisher(JointTrajectory, '/ur/joint_trajectory', VOLATILE)
    trajectory = JointTrajectory(joint_names=NAMES, points=[
        JointTrajectoryPoint(positions=array('d', q[k]), velocities=array('d', qd[k]),
                             accelerations=array('d', qdd[k]),
                             time_from_start=duration_from_seconds(float(times[k])))
        for k in range(POINTS)])
    try:
        ros_client.wait_until(client_node, lambda: publisher.get_subscription_count() >= 1,
                              TIMEOUT, 'the trajectory subscription')
        publisher.publish(trajectory)
        ros_client.wait_until(client_node, lambda: any(
            len(p.time_from_start) == POINTS for p in profiles), TIMEOUT, 'the profile')
    finally:
        client_node.destroy_publisher(publisher)
        client_node.destroy_subscription(subscription)
    profile = [p for p in profiles if len(p.time_from_start) == POINTS][-1]
    assert list(profile.joint_names) == NAMES
    terms, zero = profile_terms(profile), np.zeros(6)
    for k in range(POINTS):
        pq = configuration(model, q[k])
        mass = pinocchio.crba(model, data, pq)
        mass = np.triu(mass) + np.triu(mass, 1).T
        gravity = pinocchio.computeGeneralizedGravity(model, data, pq).copy()
        velocity = pinocchio.rnea(model, data, pq, qd[k], zero) - gravity
        centripetal = sum(pinocchio.rnea(model, data, pq, qd[k, j] * np.eye(6)[j], zero)
                          - gravity for j in range(6))
        expected = {'effective_inertia': np.diag(mass) * qdd[k],
                    'coupling_inertia': mass @ qdd[k] - np.diag(mass) * qdd[k],
                    'actuator_inertia': zero, 'centripetal': centripetal,
                    'coriolis': velocity - centripetal, 'gravity': gravity,
                    'total': pinocchio.rnea(model, data, pq, qd[k], qdd[k])}
        for name, value in expected.items():
            np.testing.assert_allclose(terms[name][k], value, rtol=0, atol=1e-9, err_msg=name)
    assert node.poll() is None


def test_live_states_of_a_six_joint_arm_give_pinocchios_gravity(client_node, arm):
    node, model = arm
    data = model.createData()
    gravities = []
    subscription = client_node.create_subscription(JointState, '/ur/live/gravity_torques',
                                                   gravities.append, STREAM)
    publisher = client_node.create_publisher(JointState, '/ur/joint_states', STREAM)
    order = [3, 0, 5, 1, 4, 2]
    times = 100.0 + 0.01 * np.arange(20)
    q, qd, _ = motion(times)
    try:
        ros_client.wait_until(client_node, lambda: publisher.get_subscription_count() >= 1,
                              TIMEOUT, 'the joint_states subscription')
        for k, t in enumerate(times):
            publisher.publish(JointState(
                header=Header(stamp=time_from_nanoseconds(int(round(t * 1e9)))),
                name=[NAMES[j] for j in order] + ['gripper'],
                position=array('d', list(q[k, order]) + [0.1]),
                velocity=array('d', list(qd[k, order]) + [0.0])))
        ros_client.wait_until(client_node, lambda: len(gravities) >= 10, TIMEOUT,
                              'live gravity torques')
    finally:
        client_node.destroy_publisher(publisher)
        client_node.destroy_subscription(subscription)
    stamps = np.round(times * 1e9).astype(np.int64).tolist()
    for message in gravities:
        assert list(message.name) == NAMES
        k = stamps.index(message.header.stamp.sec * 1_000_000_000 + message.header.stamp.nanosec)
        np.testing.assert_allclose(message.position, q[k], rtol=0, atol=1e-12)
        expected = pinocchio.computeGeneralizedGravity(model, data, configuration(model, q[k]))
        np.testing.assert_allclose(message.effort, expected, rtol=0, atol=1e-9)
    assert node.poll() is None
