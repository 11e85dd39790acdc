# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""dynamics_node's playback timing, without DDS: stamps, due times, bursts and waits."""

import numpy as np
import pytest
from robot_kinematics.ros.playback import BURST, Playback, schedule, TICK_NS

SECOND = 1_000_000_000


def stream(time_s, start_ns, now_ns, rate):
    stamps, due = schedule(np.asarray(time_s, dtype=float), start_ns, now_ns, rate, 3600.0)
    n = len(stamps)
    return Playback('base_link', ['a'], {'total': [[0.0]] * n}, [[0.0]] * n, [[0.0]] * n,
                    stamps, due)


def test_points_are_stamped_at_the_start_and_due_at_the_paced_time_from_now():
    start, now = 5 * SECOND, 7 * SECOND  # the start has passed: due from now
    playback = stream([0.0, 0.5, 1.0], start, now, rate=2.0)
    assert playback.stamps.tolist() == [start, start + SECOND // 2, start + SECOND]
    assert playback.due_ns.tolist() == [now, now + SECOND // 4, now + SECOND // 2]
    future = stream([0.0, 1.0], 9 * SECOND, now, rate=1.0)  # a future start: due from it
    assert future.due_ns.tolist() == [9 * SECOND, 10 * SECOND]


def test_a_paced_stream_gives_what_is_due_and_waits_for_the_next_within_the_tick_range():
    now = 10 * SECOND
    playback = stream(np.arange(5) * 0.05, now, now, rate=1.0)  # due every 50 ms
    assert list(playback.due(now)) == [0]
    playback.sent = 1
    assert playback.wait(now) == 50_000_000
    assert list(playback.due(now + 120_000_000)) == [1, 2]
    playback.sent = 3
    assert playback.wait(now + 149_900_000) == TICK_NS[0]  # 0.1 ms away: the shortest tick
    later = stream([0.0, 5.0], now, now, 1.0)
    later.sent = 1
    assert later.wait(now) == TICK_NS[1]  # 5 s away: at most the longest tick
    playback.sent = 5
    assert playback.finished and list(playback.due(now + SECOND)) == []


def test_at_rate_0_every_point_is_due_at_once_a_burst_a_tick():
    playback = stream(np.linspace(0.0, 1.0, 2 * BURST + 5), 0, 0, rate=0.0)
    assert playback.due_ns is None
    sizes = []
    while not playback.finished:
        due = playback.due(0)
        sizes.append(len(due))
        playback.sent = due[-1] + 1
    assert sizes == [BURST, BURST, 5]


@pytest.mark.parametrize('time_s, start_ns, words', [
    ([0.0, 3601.0], 0, 'would end 3601 s from now'),
    ([0.0, 1e300], 0, 'would end 1e[+]300 s'),  # refused in floats: no int64 overflow
    ([0.0, 1.0], 3600 * SECOND, 'would end 3601 s from now'),  # the wait for a future start
])
def test_a_playback_longer_than_its_limit_is_refused_before_any_stamp(time_s, start_ns, words):
    with pytest.raises(ValueError, match=words):
        schedule(np.array(time_s), start_ns, 0, 1.0, 3600.0)


def test_a_large_playback_says_so():
    assert stream(np.zeros(10_000), 0, 0, 0.0).large
    assert not stream(np.zeros(9_999), 0, 0, 0.0).large
