# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""Package metadata and shipped parameters agree with the code."""

import json
import pathlib
import re
import subprocess
import sys
import xml.etree.ElementTree as ET

import robot_kinematics
from robot_kinematics.core.models import SixLinkArm, ThreeLinkArm
import yaml

ROOT = pathlib.Path(__file__).resolve().parents[1]


def test_one_version_everywhere():
    xml_version = ET.parse(ROOT / 'package.xml').getroot().findtext('version')
    setup_version = re.search(r"version='([^']+)'", (ROOT / 'setup.py').read_text()).group(1)
    assert xml_version == setup_version == robot_kinematics.__version__
    assert f'{xml_version} (' in (ROOT / 'CHANGELOG.rst').read_text()


def test_params_file_holds_the_model_defaults():
    params = yaml.safe_load((ROOT / 'config' / 'robot_kinematics.yaml').read_text())
    ik = params['ik_service_node']['ros__parameters']
    arm6 = SixLinkArm()
    assert [ik[k] for k in ('l1', 'l2', 'l3', 'l4', 'le')] == [arm6.l1, arm6.l2, arm6.l3,
                                                               arm6.l4, arm6.le]
    arm3 = ThreeLinkArm()
    dynamics = params['dynamics_node']['ros__parameters']
    assert tuple(dynamics['lengths']) == arm3.lengths
    assert tuple(dynamics['masses']) == arm3.masses
    assert tuple(dynamics['actuator_inertias']) == arm3.actuator_inertias
    assert dynamics['gravity'] == arm3.gravity
    assert params['trajectory_node']['ros__parameters']['lengths'] == dynamics['lengths']


ROS_FREE = ('robot_kinematics.core', 'robot_kinematics.paper', 'robot_kinematics.report',
            'robot_kinematics.cli')
"""Modules that must load no ROS package, directly or through what they import."""


def test_the_core_and_the_ros_free_cli_load_no_ros_package():
    """Ask the import machinery, in a fresh interpreter, what importing them loaded."""
    code = ('import importlib, json, sys\n'
            f'for name in {ROS_FREE!r}:\n'
            '    importlib.import_module(name)\n'
            'print(json.dumps(sorted({m.split(".")[0] for m in sys.modules})))')
    done = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True,
                          check=True)
    loaded = json.loads(done.stdout)
    ros = [name for name in loaded
           if name in {'rclpy', 'launch', 'launch_ros', 'ament_index_python', 'rpyutils'}
           or name.endswith(('_msgs', '_interfaces')) or name.startswith('rosidl')]
    assert ros == [], ros
    assert 'numpy' in loaded  # the probe does see what was imported
