# Copyright 2026 The robot_kinematics authors
# SPDX-License-Identifier: Apache-2.0
"""
The six-term breakdown of a 6-joint URDF arm beside Pinocchio's split, per sample, one thread.

The UR5e of ``urdf/robots/`` with an inertial drawn (seeded) on every link: ours at 1e5
samples (``chain_torque_terms``); Pinocchio's split per sample (``crba``, generalized gravity,
``rnea`` at each unit velocity vector and at the whole velocity), checked against ours. Each
is the best of three runs; the peak is what NumPy allocated above the inputs (tracemalloc).
"""

import pathlib
import sys
import time
import tracemalloc

import numpy as np
import pinocchio

from robot_kinematics.core.chain_dynamics import chain_torque_terms
from robot_kinematics.core.urdf_chain import chain_inertia_from_urdf

ROOT = pathlib.Path(__file__).resolve().parents[1]
SAMPLES = 100_000
PEER_SAMPLES = 1000


def inertial_urdf(seed: int = 7) -> str:
    rng = np.random.default_rng(seed)
    text = (ROOT / 'urdf' / 'robots' / 'ur5e.urdf').read_text()
    for k in range(1, 7):
        diagonal = ' '.join(f'i{a}{a}="{v:.6f}"' for a, v in zip('xyz', rng.uniform(0.01, 0.1, 3)))
        xyz = ' '.join(f'{v:.4f}' for v in rng.uniform(-0.1, 0.1, 3))
        text = text.replace(f'<link name="link_{k}">', f'<link name="link_{k}"><inertial>'
                            f'<origin xyz="{xyz}" rpy="0 0 0" /><mass value='
                            f'"{rng.uniform(0.5, 8.0):.4f}" /><inertia {diagonal} ixy="0" '
                            f'ixz="0" iyz="0" /></inertial>')
    return text


def _timed(function, *args) -> float:
    started = time.perf_counter()
    function(*args)
    return time.perf_counter() - started


def _pinocchio_split(pin_model, data, q, qd):
    """Split the first PEER_SAMPLES states; return the last one's gravity and centripetal."""
    zero, eye = np.zeros(6), np.eye(6)
    for k in range(PEER_SAMPLES):
        mass = pinocchio.crba(pin_model, data, q[k])
        gravity = pinocchio.computeGeneralizedGravity(pin_model, data, q[k]).copy()
        centripetal = sum(pinocchio.rnea(pin_model, data, q[k], qd[k, j] * eye[j], zero)
                          - gravity for j in range(6))
        velocity = pinocchio.rnea(pin_model, data, q[k], qd[k], zero) - gravity
        _ = (np.triu(mass) + np.triu(mass, 1).T, centripetal, velocity)
    return gravity, centripetal


def main() -> int:
    text = inertial_urdf()
    model = chain_inertia_from_urdf(text)
    pin_model = pinocchio.buildModelFromXML(text)
    pin_model.gravity.linear = np.array(model.gravity)
    data = pin_model.createData()
    rng = np.random.default_rng(1)
    q, qd, qdd = rng.uniform(-2.0, 2.0, (3, SAMPLES, 6))
    chain_torque_terms(model, q[:100], qd[:100], qdd[:100])
    ours = min(_timed(chain_torque_terms, model, q, qd, qdd) for _ in range(3)) / SAMPLES
    tracemalloc.start()
    terms = chain_torque_terms(model, q, qd, qdd)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    peer = min(_timed(_pinocchio_split, pin_model, data, q, qd) for _ in range(3)) / PEER_SAMPLES
    gravity, centripetal = _pinocchio_split(pin_model, data, q, qd)
    assert np.allclose(terms.gravity[PEER_SAMPLES - 1], gravity, atol=1e-9)
    assert np.allclose(terms.centripetal[PEER_SAMPLES - 1], centripetal, atol=1e-9)
    print(f'six-term breakdown, UR5e with inertials, one thread: ours {ours * 1e6:.2f} us a '
          f'sample at {SAMPLES:,} (peak {peak / 1e6:.0f} MB, outputs {6 * q.nbytes / 1e6:.0f} '
          f'MB of it); Pinocchio split {peer * 1e6:.2f} us a sample: Pinocchio / ours '
          f'{peer / ours:.2f}x')
    return 0


if __name__ == '__main__':
    sys.exit(main())
