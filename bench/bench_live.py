# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""
The live path of ``dynamics_node`` over Fast DDS on loopback: ``make bench``.

A client publishes ``joint_states`` (a smooth motion, velocities given,
stamped at the send time) at a fixed rate from one thread and receives
``live/joint_torques`` in another. For each rate: the share of states
answered, and the latency from a state's stamp to the receipt of its
breakdown (p50, p99; both DDS hops and the node's work). The node runs in its
own process on a private domain with localhost discovery.
"""

import os
import threading
import time

import numpy as np

from robot_kinematics.ros import processes

RATES_HZ = (500, 1000, 2000, 3000)
SECONDS_PER_RATE = 5.0
TARGET = (1000, 5.0)
"""At least this rate (Hz) sustained with a p99 under this latency (ms)."""


def main():
    domain = processes.private_domain_id()
    env = processes.isolated_environment(domain)
    os.environ.update({k: env[k] for k in ('ROS_DOMAIN_ID', 'ROS_AUTOMATIC_DISCOVERY_RANGE')})
    started = processes.start_node('dynamics_node', env=env)
    import rclpy
    from robot_kinematics.ros import client as ros_client
    rclpy.init()
    node = rclpy.create_node('bench_live_client')
    executor = ros_client.executor_for(node)
    spinner = threading.Thread(target=executor.spin, daemon=True)
    try:
        received = connect(node)
        spinner.start()
        results = [measure(node, received, rate) for rate in RATES_HZ]
        kept = [r for r in results if r['answered'] >= 0.99 and r['p99_ms'] < TARGET[1]]
        best = max((r['rate'] for r in kept), default=0)
        print(f'live path: the highest rate tried kept up with (>= 99 % answered, p99 < '
              f'{TARGET[1]:g} ms): {best} Hz (target >= {TARGET[0]} Hz)')
    finally:
        executor.shutdown(timeout_sec=1.0)
        node.destroy_node()
        rclpy.try_shutdown()
        processes.stop(started)


def connect(node):
    """Subscribe to the breakdown; return the list of (stamp ns, receipt ns) it fills."""
    from rclpy.qos import QoSProfile
    from robot_kinematics.ros import client as ros_client
    from robot_kinematics.ros.conversions import nanoseconds
    from robot_kinematics.ros.qos import STREAM
    from robot_kinematics_msgs.msg import JointTorques
    from sensor_msgs.msg import JointState
    received = []
    deep = QoSProfile(depth=10000, reliability=STREAM.reliability, durability=STREAM.durability)
    node.create_subscription(JointTorques, 'live/joint_torques', lambda m: received.append(
        (nanoseconds(m.header.stamp), time.time_ns())), deep)
    node.publisher = node.create_publisher(JointState, 'joint_states', 10)
    ros_client.wait_until(node, lambda: node.publisher.get_subscription_count() > 0, 30.0,
                          'dynamics_node')
    # Warm up until the node's side has matched too.
    deadline = time.monotonic() + 30.0
    while not received and time.monotonic() < deadline:
        publish(node, 0.0)
        ros_client.executor_for(node).spin_once(timeout_sec=0.01)
    return received


def publish(node, t: float) -> int:
    from robot_kinematics.ros.conversions import time_from_nanoseconds
    from sensor_msgs.msg import JointState
    stamp = time.time_ns()
    message = JointState(name=['three_link_joint_1', 'three_link_joint_2', 'three_link_joint_3'],
                         position=[0.3 * np.sin(t), 0.6 + 0.2 * np.sin(1.3 * t), -0.9],
                         velocity=[0.3 * np.cos(t), 0.26 * np.cos(1.3 * t), 0.0])
    message.header.stamp = time_from_nanoseconds(stamp)
    node.publisher.publish(message)
    return stamp


def measure(node, received, rate: int) -> dict:
    time.sleep(0.3)  # let the previous rate's answers drain
    received.clear()
    count = int(rate * SECONDS_PER_RATE)
    period = 1.0 / rate
    sent = []
    start = time.perf_counter()
    for k in range(count):
        wait = start + k * period - time.perf_counter()
        if wait > 0:
            time.sleep(wait)  # releases the GIL to the receiving thread
        sent.append(publish(node, k * period))
    time.sleep(0.5)
    answered = dict(received)
    latencies = np.array([answered[s] - s for s in sent if s in answered]) * 1e-6
    p50, p99 = (np.percentile(latencies, [50, 99]) if len(latencies) else (np.inf, np.inf))
    share = len(latencies) / count
    achieved = count / (time.perf_counter() - start - 0.5)
    print(f'live path at {rate} Hz ({achieved:,.0f} Hz sent, {count} states): '
          f'{share:.1%} answered, latency p50 {p50:.2f} ms, p99 {p99:.2f} ms')
    return {'rate': rate, 'answered': share, 'p50_ms': p50, 'p99_ms': p99}


if __name__ == '__main__':
    main()
