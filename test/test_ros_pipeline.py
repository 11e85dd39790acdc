# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""trajectory_node -> dynamics_node over real Fast DDS, in separate processes."""

import time

import numpy as np
import pytest

from robot_kinematics import paper
from robot_kinematics.core.dynamics import joint_torque_terms, TERM_NAMES
from robot_kinematics.core.models import ThreeLinkArm
from robot_kinematics.core.trajectory import straight_line
from robot_kinematics.ros import client as ros_client
from robot_kinematics.ros.conversions import duration_from_seconds
from robot_kinematics.ros.qos import LATCHED, STREAM
from sensor_msgs.msg import JointState
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

ARM = ThreeLinkArm()


@pytest.fixture(scope='module')
def pipeline(launch):
    return {'trajectory': launch('trajectory_node'), 'dynamics': launch('dynamics_node')}


@pytest.fixture(scope='module')
def trajectories(client_node, pipeline):
    received = []
    client_node.create_subscription(JointTrajectory, 'joint_trajectory', received.append, LATCHED)
    ros_client.wait_until(client_node, lambda: received, 20.0, 'the latched trajectory')
    return received


@pytest.fixture(scope='module')
def torques(client_node, pipeline):
    collector = ros_client.TorqueCollector(client_node)
    collector.wait_for_publisher(20.0)
    return collector


def expected_move(speed):
    return straight_line(ARM, paper.LINE_START, paper.LINE_END, speed, 0.01)


def test_published_trajectory_is_the_core_move(trajectories):
    message = trajectories[-1]
    move = expected_move(0.5)
    assert list(message.joint_names) == ['joint_1', 'joint_2', 'joint_3']
    assert len(message.points) == len(move.time)
    for field, values in (('positions', move.q), ('velocities', move.qd),
                          ('accelerations', move.qdd)):
        received = np.array([getattr(p, field) for p in message.points])
        np.testing.assert_allclose(received, values, rtol=0, atol=1e-15)


def test_speed_change_drives_the_dynamics_node_end_to_end(client_node, trajectories, torques):
    count = len(trajectories)
    results = ros_client.set_parameters(client_node, 'trajectory_node', {'peak_speed': 1.0})
    assert results[0].successful
    ros_client.wait_until(client_node, lambda: len(trajectories) > count, 20.0,
                          'the 1.0 m/s trajectory')
    move = expected_move(1.0)
    assert len(trajectories[-1].points) == len(move.time)
    received = torques.for_trajectory(trajectories[-1], 20.0)
    expected = joint_torque_terms(ARM, move.q, move.qd, move.qdd)
    for name in TERM_NAMES:
        np.testing.assert_allclose(np.array([getattr(m, name) for m in received]),
                                   getattr(expected, name), rtol=0, atol=1e-12, err_msg=name)
    np.testing.assert_allclose(np.array([m.total for m in received]), expected.total,
                               rtol=0, atol=1e-12)
    start = trajectories[-1].header.stamp
    stamps = [(m.header.stamp.sec - start.sec) + (m.header.stamp.nanosec - start.nanosec) * 1e-9
              for m in received]
    np.testing.assert_allclose(stamps, move.time, atol=1e-9)


@pytest.mark.parametrize('change, words', [
    ({'peak_speed': 0.0}, 'peak_speed'),
    ({'peak_speed': -1.0}, 'peak_speed'),
    ({'end': [0.4, 0.25, 0.9]}, 'leaves the usable workspace'),
    ({'end': list(paper.LINE_START)}, 'differ'),
    ({'profile': 'sine'}, 'profile'),
])
def test_invalid_parameter_is_rejected_and_the_old_trajectory_kept(client_node, trajectories,
                                                                   change, words):
    last = trajectories[-1]
    results = ros_client.set_parameters(client_node, 'trajectory_node', change)
    assert not results[0].successful and words in results[0].reason
    late = []
    probe = client_node.create_subscription(JointTrajectory, 'joint_trajectory', late.append,
                                            LATCHED)
    try:
        ros_client.wait_until(client_node, lambda: late, 20.0, 'the latched trajectory')
        assert late[-1].header.stamp == last.header.stamp
    finally:
        client_node.destroy_subscription(probe)


def test_late_dynamics_node_still_gets_the_trajectory(client_node, launch, trajectories):
    late = launch('dynamics_node', '-r', '__ns:=/late',
                  '-r', 'joint_trajectory:=/joint_trajectory', alias='late_dynamics')
    n_points = len(trajectories[-1].points)
    words = f'publishing the torques of a {n_points}-point trajectory'
    ros_client.wait_until(client_node, lambda: words in late.log_path.read_text(), 30.0,
                          'the late dynamics node to receive the latched trajectory')


def test_term_topics_carry_the_terms_in_effort(client_node, trajectories):
    gravity = []
    client_node.create_subscription(JointState, 'joint_torques/gravity', gravity.append, STREAM)
    ros_client.wait_until(client_node, lambda: client_node.count_publishers(
        'joint_torques/gravity') > 0, 20.0, 'the gravity topic')
    count = len(trajectories)
    results = ros_client.set_parameters(client_node, 'trajectory_node', {'peak_speed': 0.5})
    assert results[0].successful
    ros_client.wait_until(client_node, lambda: len(trajectories) > count, 20.0,
                          'the 0.5 m/s trajectory')
    wanted = ros_client.point_stamps(trajectories[-1])
    move = expected_move(0.5)

    def this_move():
        return [m for m in gravity if ros_client.nanoseconds(m.header.stamp) in wanted]
    ros_client.wait_until(client_node, lambda: len(this_move()) >= len(move.time), 20.0,
                          'gravity messages of the new move')
    expected = joint_torque_terms(ARM, move.q, move.qd, move.qdd).gravity
    np.testing.assert_allclose([m.effort for m in this_move()], expected, rtol=0, atol=1e-12)


def publish_trajectory(node, trajectory):
    publisher = node.create_publisher(JointTrajectory, 'joint_trajectory', LATCHED)
    ros_client.wait_until(node, lambda: publisher.get_subscription_count() >= 2, 20.0,
                          'the dynamics nodes to subscribe')
    publisher.publish(trajectory)
    return publisher


def point(k, **fields):
    values = {'positions': [0.1, 0.2, -0.3], 'velocities': [0.0] * 3,
              'accelerations': [0.0] * 3, 'time_from_start': duration_from_seconds(0.1 * k)}
    values.update(fields)
    return JointTrajectoryPoint(**values)


def trajectory(names=('joint_1', 'joint_2', 'joint_3'), points=None):
    points = [point(k) for k in range(3)] if points is None else points
    return JointTrajectory(joint_names=list(names), points=points)


BAD_TRAJECTORIES = [
    (trajectory(names=('joint_1', 'joint_2', 'elbow')), "['joint_1', 'joint_2', 'elbow'] are not"),
    (trajectory(names=('joint_1', 'joint_2')), "['joint_1', 'joint_2'] are not"),
    (trajectory(points=[]), 'no points'),
    (trajectory(points=[point(0, positions=[0.1, 0.2])]), 'point 0 has 2 positions'),
    (trajectory(points=[point(0), point(1, velocities=[0.0])]), 'point 1 has 1 velocities'),
    (trajectory(points=[point(k, positions=[0.1, float('nan'), 0.3]) for k in range(3)]),
     'point 0 has NaN or infinite positions'),
    (trajectory(points=[point(0), point(1), point(1)]), 'point 2 is at 0.1 s'),
    (trajectory(points=[point(0), point(1, velocities=[], accelerations=[])]),
     'some points have velocities'),
    (trajectory(points=[point(k, velocities=[1e200] * 3) for k in range(3)]),
     'torques overflow'),
]


def rejections(process):
    return [line for line in process.log_path.read_text().splitlines()
            if 'rejected a trajectory' in line]


@pytest.mark.parametrize('bad, words', BAD_TRAJECTORIES)
def test_bad_trajectories_are_rejected_with_a_logged_reason(client_node, pipeline, torques, bad,
                                                            words):
    dynamics = pipeline['dynamics']
    count, logged = len(torques.messages), len(rejections(dynamics))
    publisher = publish_trajectory(client_node, bad)
    try:
        ros_client.wait_until(client_node, lambda: len(rejections(dynamics)) > logged, 20.0,
                              'the dynamics node to log a rejection')
    finally:
        client_node.destroy_publisher(publisher)
    assert words in rejections(dynamics)[-1]
    assert len(torques.messages) == count
    assert dynamics.poll() is None


def test_missing_rates_are_derived_from_the_positions(client_node, pipeline, torques):
    move = expected_move(0.5)
    points = [point(k, positions=q, velocities=[], accelerations=[],
                    time_from_start=duration_from_seconds(t))
              for k, (t, q) in enumerate(zip(move.time, move.q.tolist()))]
    sent = trajectory(points=points)
    sent.header.stamp = client_node.get_clock().now().to_msg()
    publisher = publish_trajectory(client_node, sent)
    try:
        received = torques.for_trajectory(sent, 20.0)
    finally:
        client_node.destroy_publisher(publisher)
    expected = joint_torque_terms(ARM, move.q, move.qd, move.qdd)
    # Second-order differences of a 10 ms sampling: close to the exact rates, not equal.
    np.testing.assert_allclose(np.array([m.gravity for m in received]), expected.gravity,
                               atol=1e-12)
    total = np.array([m.total for m in received])
    assert np.abs(total - expected.total)[2:-2].max() < 0.05 * np.abs(expected.total).max()
    assert 'derived them from the positions' in pipeline['dynamics'].log_path.read_text()


def test_tool_path_follows_the_straight_line(client_node, pipeline):
    from nav_msgs.msg import Path
    paths = []
    client_node.create_subscription(Path, 'tool_path', paths.append, LATCHED)
    ros_client.wait_until(client_node, lambda: paths, 20.0, 'the latched tool path')
    positions = np.array([[p.pose.position.x, p.pose.position.y, p.pose.position.z]
                          for p in paths[-1].poses])
    speed = 0.5 if len(positions) == len(expected_move(0.5).time) else 1.0
    np.testing.assert_allclose(positions, expected_move(speed).position, atol=1e-15)
    assert paths[-1].header.frame_id == 'base_link'


@pytest.mark.parametrize('change, words', [
    ({'masses': [20.0, -6.6, 7.5]}, 'masses'),
    ({'lengths': [0.0, 0.4]}, 'lengths must hold 3'),
    ({'playback_rate': -1.0}, 'playback_rate'),
    ({'playback_rate': float('inf')}, 'playback_rate'),
    ({'joint_names': ['a', 'b']}, 'joint_names'),
    ({'joint_names': ['a', 'a', 'b']}, 'distinct'),
])
def test_dynamics_node_rejects_bad_parameters(client_node, pipeline, change, words):
    results = ros_client.set_parameters(client_node, 'dynamics_node', change)
    assert not results[0].successful and words in results[0].reason
    assert pipeline['dynamics'].poll() is None


def test_paced_playback_spreads_the_points_over_the_scaled_duration(
        client_node, pipeline, trajectories, torques):
    rate = 4.0
    assert ros_client.set_parameters(client_node, 'dynamics_node',
                                     {'playback_rate': rate})[0].successful
    try:
        count = len(trajectories)
        assert ros_client.set_parameters(client_node, 'trajectory_node',
                                         {'peak_speed': 0.5})[0].successful
        ros_client.wait_until(client_node, lambda: len(trajectories) > count, 20.0,
                              'the republished trajectory')
        wanted = ros_client.point_stamps(trajectories[-1])
        arrivals = {}

        def new_messages():
            for message in torques.messages:
                stamp = ros_client.nanoseconds(message.header.stamp)
                if stamp in wanted and stamp not in arrivals:
                    arrivals[stamp] = time.monotonic()
            return len(arrivals)
        ros_client.wait_until(client_node, lambda: new_messages() == len(wanted), 20.0,
                              'the paced torques')
        spread = max(arrivals.values()) - min(arrivals.values())
        duration = expected_move(0.5).time[-1] / rate
        assert 0.8 * duration < spread < duration + 1.0
    finally:
        ros_client.set_parameters(client_node, 'dynamics_node', {'playback_rate': 0.0})
