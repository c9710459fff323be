"""Whether the upright marker drops into the holder when the hand opens over it (docs/results.md).

Run from the repository root::

    python docs/results/insert_probe.py JITTER_CM N [insert]

N insert-marker training starts (training objects, seed 0), each followed by the training
reset's approach (``sim/resets.py``, as ``reset_start`` does in training) with the hand jittered
up to ``JITTER_CM`` from over the holder's centre; then the gripper is opened for 15 steps (or,
with ``insert``, the oracle's insertion runs). Prints each start's horizontal distance from the
holder's centre and whether the marker ended inserted, by the simulator's truth: this measures
the reset's starts, it trains nothing.
"""

from __future__ import annotations

import sys

import numpy as np

from sim import oracle, resets, samplers, truth
from sim.scene import DeskScene


def main(jitter_cm: float, n: int, insert: bool = False) -> tuple[int, int]:
    """(starts within the ``over holder`` stage's 1.5 cm, insertions), of ``n``."""
    rng = np.random.default_rng(0)
    over = inserted = 0
    with DeskScene() as scene:
        for i in range(n):
            start = samplers.sample_skill(scene, "insert-marker", rng, "train")
            oracle.run(scene, resets.approach(scene, "insert-marker", start.targets, rng, jitter_cm), 80)
            ee, _ = scene.ee_pose()
            holder, _ = scene.pose(scene.holder)
            d = float(np.linalg.norm((ee - holder)[:2]))
            over += d < 0.015
            controller = oracle.insert_marker(scene) if insert else oracle.wait(scene, 15, oracle.OPEN)
            oracle.run(scene, controller, 100)
            ok = truth.inserted(scene, start.targets[0])
            inserted += ok
            print(f"{i}: {d * 100:.1f} cm from the centre, {(ee - holder)[2] * 100:.1f} cm above; inserted {ok}")
    print(f"over the holder {over}, inserted {inserted}, of {n}")
    return over, inserted


if __name__ == "__main__":
    main(float(sys.argv[1]), int(sys.argv[2]), len(sys.argv) > 3 and sys.argv[3] == "insert")
