# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""
Show the 3-link arm following the straight line in RViz.

Starts the project's nodes, ``robot_state_publisher`` with the shipped
``urdf/three_link_arm.urdf`` (the generator's output; it publishes
``robot_description`` and the arm's TF from ``joint_states``) and ``rviz2``
with ``rviz/display.rviz``. Each of those two is started only if it is
installed; otherwise the launch says how to install it, and without
``robot_state_publisher`` the project's ``description_node`` publishes
``robot_description``. ``dynamics_node`` loops its playback here, so that
the arm keeps moving.
"""

import os

from ament_index_python.packages import get_package_prefix, get_package_share_directory
from ament_index_python.packages import PackageNotFoundError
from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument, LogInfo
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node

PACKAGE = 'robot_kinematics'


def installed(package: str) -> bool:
    """Tell whether ``package`` is in the ament index."""
    try:
        get_package_prefix(package)
    except PackageNotFoundError:
        return False
    return True


def generate_launch_description():
    share = get_package_share_directory(PACKAGE)
    params = LaunchConfiguration('params_file')
    with open(os.path.join(share, 'urdf', 'three_link_arm.urdf')) as urdf:
        description = urdf.read()
    actions = [
        DeclareLaunchArgument('params_file',
                              default_value=os.path.join(share, 'config', 'robot_kinematics.yaml'),
                              description='ROS params file for the nodes'),
        *[Node(package=PACKAGE, executable=name, name=name, parameters=[params], output='screen')
          for name in ('ik_service_node', 'trajectory_node')],
        Node(package=PACKAGE, executable='dynamics_node', name='dynamics_node',
             parameters=[params, {'loop_playback': True}], output='screen'),
    ]
    if installed('robot_state_publisher'):
        actions.append(Node(package='robot_state_publisher', executable='robot_state_publisher',
                            parameters=[{'robot_description': description}], output='screen'))
    else:
        actions += [
            LogInfo(msg='robot_state_publisher is not installed (apt install '
                        'ros-jazzy-robot-state-publisher): no TF for RViz; description_node '
                        'publishes robot_description instead'),
            Node(package=PACKAGE, executable='description_node', name='description_node',
                 parameters=[params], output='screen')]
    if installed('rviz2'):
        actions.append(Node(package='rviz2', executable='rviz2', output='screen',
                            arguments=['-d', os.path.join(share, 'rviz', 'display.rviz')]))
    else:
        actions.append(LogInfo(msg='rviz2 is not installed (apt install ros-jazzy-rviz2); the '
                                   'nodes run without it'))
    return LaunchDescription(actions)
