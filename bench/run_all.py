# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""
Benchmarks of the numerical core, on one core: ``make bench``.

Prints per-item time and throughput (best of several repeats, after a warm-up)
for batch and single-pose IK, the batch torque breakdown and trajectory
generation, the peak memory of the 1e6-sample breakdown, and the targets of
issue 10. Not part of the test suite.
"""

import os

for _variable in ('OMP_NUM_THREADS', 'OPENBLAS_NUM_THREADS', 'MKL_NUM_THREADS'):
    os.environ[_variable] = '1'

import subprocess  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

from robot_kinematics.core import (  # noqa: E402
    forward_kinematics, joint_torque_terms, move_duration, SixLinkArm, solve_ik, straight_line,
    TERM_NAMES, ThreeLinkArm)


def best_time(function, repeats: int) -> float:
    """Best wall time of ``function()`` over ``repeats`` runs after one warm-up, in s."""
    function()
    best = float('inf')
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        best = min(best, time.perf_counter() - start)
    return best


def report(name: str, seconds: float, items: int, unit: str, target: str = ''):
    per_item = seconds / items
    scale, label = (1e9, 'ns') if per_item < 1e-6 else (1e6, 'us')
    print(f'{name:<38} {per_item * scale:9.1f} {label}/{unit:<7} {items / seconds:14,.0f} '
          f'{unit}/s  {target}')


def peak_memory_of_breakdown(n: int) -> tuple[float, float]:
    """
    Peak memory of an n-sample breakdown, in MiB, measured in a fresh process.

    Returns the peak of NumPy's traced allocations (inputs, work arrays and
    result) and the process's peak resident set size.
    """
    code = ('import resource, tracemalloc; import numpy as np; '
            'from robot_kinematics.core import joint_torque_terms, ThreeLinkArm; '
            'tracemalloc.start(); '
            f'q = np.random.default_rng(0).normal(size=(3, {n}, 3)); '
            'terms = joint_torque_terms(ThreeLinkArm(), *q); '
            'print(tracemalloc.get_traced_memory()[1], '
            'resource.getrusage(resource.RUSAGE_SELF).ru_maxrss)')
    done = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True, check=True)
    traced, rss_kib = done.stdout.split()
    return int(traced) / 2 ** 20, int(rss_kib) / 1024


def main():
    rng = np.random.default_rng(0)
    arm6, arm3 = SixLinkArm(), ThreeLinkArm()
    print(f'numpy {np.__version__}, python {sys.version.split()[0]}, one thread\n')
    # First, while this process is small: a child's peak RSS starts from its parent's.
    traced, resident = peak_memory_of_breakdown(1_000_000)
    print(f'{"peak memory, breakdown N=1e6":<38} {traced:9.1f} MiB allocated by NumPy, '
          f'{resident:.1f} MiB peak RSS of the process  target < 300 MiB')
    for n in (100_000, 1_000_000):
        poses = forward_kinematics(arm6.chain, rng.uniform(-np.pi, np.pi, (n, 6)))
        seconds = best_time(lambda: solve_ik(arm6, poses), 3 if n > 100_000 else 7)
        report(f'batch IK, 8 solutions + residuals, N={n:.0e}', seconds, n, 'pose',
               f'{8 * n / seconds:,.0f} solutions/s, target >= 8,000,000')
    pose = poses[0]
    seconds = best_time(lambda: [solve_ik(arm6, pose) for _ in range(1000)], 5)
    report('single-pose IK, 8 solutions', seconds, 1000, 'pose',
           f'{seconds / 8000 * 1e6:.1f} us/solution, target < 6')
    for n in (100_000, 1_000_000):
        q, qd, qdd = rng.normal(size=(3, n, 3))
        seconds = best_time(lambda: joint_torque_terms(arm3, q, qd, qdd), 3 if n > 100_000 else 7)
        report(f'torque breakdown, N={n:.0e}', seconds, n, 'sample',
               'target >= 10,000,000 sample/s at 1e6')
    # What a fresh result costs before any arithmetic: glibc maps an allocation this large
    # anew each call, and the kernel faults in and zeroes every page of it on first write.
    result = np.empty((len(TERM_NAMES), 3, n))
    fresh = best_time(lambda: np.empty(result.shape).fill(1.0), 3)
    reused = best_time(lambda: result.fill(1.0), 3)
    print(f'  of which the fresh {result.nbytes / 1e6:.0f} MB result: '
          f'{(fresh - reused) / n * 1e9:.1f} ns/sample to fault its pages in (one write pass: '
          f'{fresh / n * 1e9:.1f} ns/sample into new memory, {reused / n * 1e9:.1f} into used)')
    start, end = (0.4, -0.25, 0.0), (0.4, 0.25, 0.5)
    period = move_duration(start, end, 0.5) / 10_000  # 1e4 intervals of the 0.5 m/s move
    seconds = best_time(lambda: straight_line(arm3, start, end, 0.5, period), 7)
    n = len(straight_line(arm3, start, end, 0.5, period).time)
    report(f'straight-line trajectory, N={n}', seconds, n, 'sample')


if __name__ == '__main__':
    main()
