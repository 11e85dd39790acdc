# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""Start the four nodes (IK, trajectory, dynamics, description) with the shipped parameters."""

import os

from ament_index_python.packages import get_package_share_directory
from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node


def generate_launch_description():
    default_params = os.path.join(get_package_share_directory('robot_kinematics'), 'config',
                                  'robot_kinematics.yaml')
    params = LaunchConfiguration('params_file')
    return LaunchDescription([
        DeclareLaunchArgument('params_file', default_value=default_params,
                              description='ROS params file for the nodes'),
        *[Node(package='robot_kinematics', executable=name, name=name, parameters=[params],
               output='screen')
          for name in ('ik_service_node', 'trajectory_node', 'dynamics_node', 'description_node')],
    ])
