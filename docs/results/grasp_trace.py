"""Where a learned grasp's trial goes, step by step (docs/results.md, "A twelfth session").

Run from the repository root::

    python docs/results/grasp_trace.py WEIGHTS SKILLS_DIR ROW [TRIALS [SPLIT]]

The row's learned skill runs from `eval skills`' seeded starts (seed 0), each trial in a world of
its own, for its full 100 steps, never stopped by its classifier (`run_learned`, as `eval skills`
runs it). Per trial it prints the step
its last stage's classifier first fired (the step `eval skills` would stop at), the furthest
stage its classifiers reached and the step each was entered, the steps at which an item was
held (the simulator's truth, read for this report only), the longest unbroken hold, the share
of steps whose gripper command changed, and the simulator's verdict at step 100.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

import numpy as np
import torch

from ember_tamp.evaluation import judge_skill, run_learned, start_action, trial_world
from ember_tamp.learning import checkpoint
from ember_tamp.planning.domain import load_domain
from ember_tamp.skillspec import load_skills
from sim import truth


def longest(flags: list[bool]) -> int:
    best = cur = 0
    for f in flags:
        cur = cur + 1 if f else 0
        best = max(best, cur)
    return best


def trace(model: Any, spec: Any, domain: Any, row: str, i: int, split: str) -> str:
    """Trial ``i`` of ``row`` in a world of its own, as ``eval skills`` runs it but never stopped."""
    H = model.cfg.H_test
    believed: list[int] = []
    entered, held, grips = [0], [], []
    with trial_world(row, i, split, 0, tuple(model.cfg.cameras)) as (scene, start, trial):

        def look(t: int, policy: Any) -> None:
            while len(entered) <= policy.k:
                entered.append(t)
            if policy.succeeded and t < H:
                believed.append(t)
            if t > 0:  # after step t - 1: the command it executed, and whether an item is held
                grips.append(float(policy.grip))
                held.append("(grasped robot)" in truth.ground_truth(scene))

        run_learned(scene, model, spec, "ember", H, trial, None, False, look)
        ok = judge_skill(domain, start.action, start.targets, scene)
    flips = float(np.mean(np.diff(grips) != 0))
    steps = [t for t, h in enumerate(held) if h]
    return (
        f"{row} #{i}: believed at {believed[0] if believed else '-'}; stages entered at "
        f"{entered}; held {len(steps)} steps (first {steps[0] if steps else '-'}, longest {longest(held)}); "
        f"flip rate {flips:.2f}; success {ok}"
    )


def main(weights: Path, skills_dir: Path, row: str, trials: int, split: str) -> None:
    torch.set_num_threads(1)
    model = checkpoint.load(weights)[0]
    skills, domain = load_skills(skills_dir), load_domain(Path("domain/ember.pddl"))
    for i in range(trials):
        print(trace(model, skills[start_action(row)], domain, row, i, split), flush=True)


if __name__ == "__main__":
    a = sys.argv[1:]
    main(Path(a[0]), Path(a[1]), a[2], int(a[3]) if len(a) > 3 else 10, a[4] if len(a) > 4 else "val")
