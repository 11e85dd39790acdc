# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""
The service floor: an empty ``std_srvs/Trigger`` service with ``solve_ik``'s QoS and runner.

``bench/bench_ros.py`` starts it in its own process and times it beside
``solve_ik``, so that the IK service's latency reads as a multiple of what any
rclpy service costs on this machine.
"""

import sys

from rclpy.node import Node
from robot_kinematics.ros import runner
from robot_kinematics.ros.qos import SERVICE
from std_srvs.srv import Trigger


class EmptyService(Node):
    """Answers ``empty`` at once."""

    def __init__(self):
        super().__init__('empty_service')
        self.create_service(Trigger, 'empty', self._answer, qos_profile=SERVICE)

    def _answer(self, request, response):
        response.success = True
        return response


if __name__ == '__main__':
    sys.exit(runner.run(EmptyService, args=sys.argv, program='empty_service'))
