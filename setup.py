# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""Install robot_kinematics with colcon (ament_python) or pip."""

from glob import glob

from setuptools import find_packages, setup

package_name = 'robot_kinematics'
share = 'share/' + package_name

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test', 'test.*']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        (share, ['package.xml']),
        (share + '/config', glob('config/*.yaml')),
        (share + '/launch', glob('launch/*.py')),
        (share + '/msg_examples', glob('msg_examples/*.yaml')),
        (share + '/urdf', glob('urdf/*.urdf')),
        (share + '/urdf/robots', glob('urdf/robots/*.urdf')),
        (share + '/rviz', glob('rviz/*.rviz')),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='robot_kinematics developers',
    maintainer_email='maintainers@robot-kinematics.invalid',
    description='Kinematics and per-term dynamics of the Kobayashi 1989 manipulators.',
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'robot-kinematics = robot_kinematics.cli:main',
            'ik_service_node = robot_kinematics.ros.entry:ik_service_node',
            'trajectory_node = robot_kinematics.ros.entry:trajectory_node',
            'dynamics_node = robot_kinematics.ros.entry:dynamics_node',
            'description_node = robot_kinematics.ros.entry:description_node',
        ],
    },
)
