"""Where the oracle's insertion passes through the stage ``over holder 7`` (the fifty-first session).

For three training starts of insert-marker: the scripted re-orientation, then the oracle's insertion,
and per frame over the holder whether ``over holder`` and ``over holder 7`` hold and how high the
held marker's lower end is above the holder's base (m). Run from the repository root:
    python docs/results/fifty-first-session/probe_low.py
"""

from __future__ import annotations

import numpy as np

from sim import oracle, samplers, stages, truth
from sim.scene import DeskScene


def main() -> None:
    with DeskScene() as scene:
        for seed in range(3):
            start = samplers.sample_skill(scene, "insert-marker", np.random.default_rng(seed))
            for _ in oracle.reorient_marker(scene):
                pass
            frames: list[tuple[bool, bool, float | None]] = []

            def on_step(_: np.ndarray, frames: list[tuple[bool, bool, float | None]] = frames) -> None:
                lo = None
                if scene.grasp is not None and scene.grasp.item is not None:
                    base = scene.pose(scene.holder)[0][2]
                    lo = round(float(scene.aabb(scene.items[scene.grasp.item].body)[0][2] - base), 3)
                frames.append((stages.holds(scene, "over holder"), stages.holds(scene, "over holder 7"), lo))

            steps = oracle.run(scene, oracle.insert_marker(scene, start.targets), on_step=on_step)
            over = [f for f in frames if f[0]]
            print(seed, steps, over, sorted(truth.ground_truth(scene)))


if __name__ == "__main__":
    main()
