# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""How rejected input is quoted: a bounded prefix and the true size."""

from robot_kinematics.core.validation import preview


def test_a_long_text_is_quoted_by_a_prefix_and_counted_without_its_quotes():
    """Issue 15.15: a 5,000-character frame_id was reported as 5,002 characters."""
    shown = preview('f' * 5000)
    assert shown == repr('f' * 64) + '... (5000 characters)'
    assert preview('short') == "'short'"
    assert len(preview(['x' * 10_000] * 100)) < 400
