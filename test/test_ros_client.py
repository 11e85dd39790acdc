# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""The project's service client (demo, ``ros solve``, tests): a lost response is asked again."""

import threading

from rclpy.executors import SingleThreadedExecutor
from robot_kinematics.ros import client as ros_client
from robot_kinematics_msgs.srv import SolveIK


class Dropped(Exception):
    """Raised by the service below instead of answering."""


def test_a_request_whose_response_is_lost_is_sent_again(ros, client_node):
    """Issue 15.7: the first call of a fresh clone's demo waited 30 s for a lost response."""
    server = ros.create_node('lossy_server')
    seen = []

    def answer(request, response):
        seen.append(request)
        if len(seen) == 1:
            raise Dropped  # no response, as when the response writer has not matched yet
        response.success = True
        return response

    server.create_service(SolveIK, '/lossy/solve_ik', answer)
    executor = SingleThreadedExecutor(context=server.context)
    executor.add_node(server)
    running = [True]

    def spin():
        while running[0]:
            try:
                executor.spin_once(timeout_sec=0.05)
            except Dropped:
                pass

    thread = threading.Thread(target=spin)
    thread.start()
    client = ros_client.solve_ik_client(client_node, '/lossy/solve_ik')
    try:
        response = ros_client.call(client_node, client, SolveIK.Request(), 30.0)
    finally:
        running[0] = False
        thread.join()
        client_node.destroy_client(client)
        server.destroy_node()
    assert response.success and len(seen) == 2
