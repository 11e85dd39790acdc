# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""How rejected input is quoted: a bounded prefix and the true size."""

import re

import pytest
from robot_kinematics.core.validation import distinct_names, preview


def test_a_long_text_is_quoted_by_a_prefix_and_counted_without_its_quotes():
    """Issue 15.15: a 5,000-character frame_id was reported as 5,002 characters."""
    shown = preview('f' * 5000)
    assert shown == repr('f' * 64) + '... (5000 characters)'
    assert preview('short') == "'short'"
    assert len(preview(['x' * 10_000] * 100)) < 400


@pytest.mark.parametrize('names, words', [
    (('a', 'b'), 'must hold 3 distinct names'),
    (('a', 'b', 'a'), "got ['a', 'b', 'a']"),
    (('a', '', 'c'), 'distinct names'),
    (('a', 'b', 'c' * 17), 'of 1 to 16 characters'),
    (('a', 'b', 3), 'distinct names'),
])
def test_joint_names_must_be_distinct_non_empty_and_short(names, words):
    with pytest.raises(ValueError, match=re.escape(words)):
        distinct_names(names, 'joint_names', 3, max_length=16)


def test_distinct_names_come_back_as_a_tuple():
    assert distinct_names(['x', 'y', 'z'], 'joint_names', 3) == ('x', 'y', 'z')
    assert distinct_names(('x' * 5000,), 'names', 1) == ('x' * 5000,)  # no length without one
