"""How often random motion from a grasp's reset start reaches its stages (results.md, session 19).

Run from the repository root::

    python docs/results/near_random.py ROW N JITTER_CM [MAX_CM] [HEIGHT_CM] [KEEP] [SPLIT]

N training-style starts of ROW (the reset motion of `sim/resets.py`, `reset_jitter_cm` =
JITTER_CM, `reset_height_cm` = HEIGHT_CM, 8 by default, four items at the site as
`grasp_items: 4` puts them), then 50 uniformly random actions each (the learner's action
space, translations up to MAX_CM per axis, 4 by default as the learner's, the gripper command
kept from the step before with probability KEEP, 0 by default: a fresh one every step, as
`mpc.gripper_keep` does): the frames where each of the skill's stages truly holds, and the true
successes. What a learned skill's own frames (`own_frames.py`) are to be set against. Nothing
is rendered.
"""

from __future__ import annotations

import sys

import numpy as np

from ember_tamp import paths
from ember_tamp.evaluation import judge_skill
from ember_tamp.learning.models import ActionSpace
from ember_tamp.planning.domain import load_domain
from ember_tamp.skillspec import find_skill
from sim import oracle, resets, samplers, stages
from sim.scene import DeskScene


def main(row: str, n: int, jitter_cm: float, max_cm: float, height_cm: float, keep: float, split: str) -> None:
    spec = find_skill(row.split("/")[0])
    space = ActionSpace(max_cm)
    domain = load_domain(paths.DOMAIN)
    frames = {s.name: 0 for s in spec.stages}
    total = successes = 0
    for i in range(n):
        rng = np.random.default_rng([7, i])
        with DeskScene() as scene:
            start = samplers.sample_skill(scene, row, rng, split, 4)
            oracle.run(scene, resets.approach(scene, spec.action, start.targets, rng, jitter_cm, height_cm), 80)
            for a in space.sample_sequences(1, 50, keep, scene.gripper)[0].numpy():
                scene.step(a)
                total += 1
                for s in spec.stages:
                    frames[s.name] += stages.stage_holds(scene, s.when)
            successes += judge_skill(domain, spec.action, start.targets, scene)
    for name, k in frames.items():
        print(f"{name}: truly holds on {k} of {total} frames ({k / total:.4f})")
    print(f"true successes: {successes} of {n}")


if __name__ == "__main__":
    a = sys.argv[1:]
    main(
        a[0],
        int(a[1]),
        float(a[2]),
        float(a[3]) if len(a) > 3 else 4.0,
        float(a[4]) if len(a) > 4 else 8.0,
        float(a[5]) if len(a) > 5 else 0.0,
        a[6] if len(a) > 6 else "train",
    )
