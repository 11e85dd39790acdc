# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""``python -m robot_kinematics``: the ``robot-kinematics`` command line."""

import sys

from robot_kinematics.cli import main

sys.exit(main())
