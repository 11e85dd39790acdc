# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""The runner's bridge between rclpy's two executors' ways of passing a message's info."""

import inspect

from rclpy.subscription import Subscription
from robot_kinematics.ros import runner


def test_a_wrapped_callback_gets_message_and_info_from_either_calling_convention():
    received = []
    deliver = runner.with_message_info(lambda message, info: received.append((message, info)))
    deliver('message', {'source_timestamp': 1})  # SingleThreadedExecutor
    deliver(('message', {'source_timestamp': 2}))  # jazzy's EventsExecutor
    assert received == [('message', {'source_timestamp': 1}),
                        ('message', {'source_timestamp': 2})]


def test_rclpy_asks_for_the_info_of_a_wrapped_callback():
    deliver = runner.with_message_info(lambda message, info: None)
    # How rclpy's Subscription.callback setter tells the two kinds of callback apart.
    signature = inspect.signature(deliver)
    assert len(signature.parameters) == 2
    holder = object.__new__(Subscription)
    Subscription.callback.fset(holder, deliver)
    assert holder._callback_type is Subscription.CallbackType.WithMessageInfo
