# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""
Following the 3-link arm's ``robot_description``, the one source of its model.

``trajectory_node`` and ``dynamics_node`` both read the arm's lengths, point
masses, rotor inertias, gravity and joint names from the ``robot_description``
topic (``std_msgs/String``; from transient-local publishers, as
``robot_state_publisher`` and ``description_node`` are, and volatile ones alike). Until a
description arrives they use the paper's arm; a description that is not the
paper's structure is refused with a warning naming what differs, and the node
keeps the arm it has. A description longer than
:data:`~robot_kinematics.core.urdf.MAX_DESCRIPTION_LENGTH` is refused before it
is parsed.
"""

from robot_kinematics.core.models import ThreeLinkArm
from robot_kinematics.core.urdf import three_link_from_urdf
from robot_kinematics.core.validation import shorten
from robot_kinematics.ros.qos import LATCHED, QUIET_SUBSCRIPTION, VOLATILE
from std_msgs.msg import String

TOPIC = 'robot_description'


def follow(node, use) -> None:
    """Call ``use(arm)`` with the 3-link arm of each new ``robot_description`` that differs."""
    state = {'arm': ThreeLinkArm(), 'text': None}

    def on_description(message: String) -> None:
        if message.data == state['text']:
            return  # the same publication through the other subscription
        state['text'] = message.data
        try:
            arm = three_link_from_urdf(message.data)
        except ValueError as error:
            node.get_logger().warning(f'refused a robot_description: {shorten(str(error), 500)}')
            return
        except Exception as error:  # a subscription callback must not end the node
            node.get_logger().error(f'failed on a robot_description: '
                                    f'{shorten(repr(error), 500)}')
            return
        if arm != state['arm']:
            state['arm'] = arm
            node.get_logger().info(
                f'robot_description: lengths {arm.lengths} m, masses {arm.masses} kg, '
                f'actuator inertias {arm.actuator_inertias} kg m^2, gravity {arm.gravity} '
                f'm/s^2, joints {list(arm.joint_names)}')
            use(arm)

    # Transient local for robot_state_publisher's latched description, volatile for a plain
    # publisher (ros2 topic pub): the same two as dynamics_node's trajectory input.
    for qos in (LATCHED, VOLATILE):
        node.create_subscription(String, TOPIC, on_description, qos,
                                 event_callbacks=QUIET_SUBSCRIPTION)
