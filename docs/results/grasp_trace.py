"""Where a learned grasp's trial goes, step by step (docs/results.md, "A twelfth session").

Run from the repository root::

    python docs/results/grasp_trace.py WEIGHTS SKILLS_DIR ROW [TRIALS [SPLIT]]

The row's learned skill runs from `eval skills`' seeded starts (seed 0) for its full 100 steps,
never stopped by its classifier, exactly as `run_learned` runs it. Per trial it prints the step
its last stage's classifier first fired (the step `eval skills` would stop at), the furthest
stage its classifiers reached and the step each was entered, the steps at which an item was
held (the simulator's truth, read for this report only), the longest unbroken hold, the share
of steps whose gripper command changed, and the simulator's verdict at step 100.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import torch

from ember_tamp.evaluation import executor_seed, judge_skill, start_action, trial_seed
from ember_tamp.learning import checkpoint
from ember_tamp.learning.models import ActionSpace
from ember_tamp.learning.policy import EmberPolicy
from ember_tamp.learning.trainer import skill_config, skill_stages
from ember_tamp.planning.domain import load_domain
from ember_tamp.skillspec import load_skills
from sim import samplers, truth
from sim.scene import DeskScene


def longest(flags: list[bool]) -> int:
    best = cur = 0
    for f in flags:
        cur = cur + 1 if f else 0
        best = max(best, cur)
    return best


def main(weights: Path, skills_dir: Path, row: str, trials: int, split: str) -> None:
    torch.set_num_threads(1)
    model = checkpoint.load(weights)[0]
    skills, domain = load_skills(skills_dir), load_domain(Path("domain/ember.pddl"))
    spec = skills[start_action(row)]
    cfg = skill_config(spec, model.cfg.model_copy(update={"method": "ember"}))
    stages = skill_stages(spec, cfg)
    index = samplers.SKILL_ROWS.index(row)
    with DeskScene(cameras=tuple(model.cfg.cameras)) as scene:
        for i in range(trials):
            trial = trial_seed(0, index, i, split)
            start = samplers.sample_skill(scene, row, np.random.default_rng(trial), split)
            seed = executor_seed(trial)
            policy = EmberPolicy(model, stages, cfg, ActionSpace(), seed=seed, grip=scene.gripper)
            believed, entered, held, grips = None, [0], [], []
            for t in range(cfg.H_test):
                z = policy.observe(scene.render())
                while len(entered) <= policy.k:
                    entered.append(t)
                if policy.succeeded and believed is None:
                    believed = t
                a = policy.choose(z)
                grips.append(float(a[4]))
                scene.step(a)
                held.append("(grasped robot)" in truth.ground_truth(scene))
            assert start.action is not None
            ok = judge_skill(domain, start.action, start.targets, scene)
            flips = float(np.mean(np.diff(grips) != 0))
            steps = [t for t, h in enumerate(held) if h]
            print(
                f"{row} #{i}: believed at {believed if believed is not None else '-'}; stages entered at "
                f"{entered}; held {len(steps)} steps (first {steps[0] if steps else '-'}, longest {longest(held)}); "
                f"flip rate {flips:.2f}; success {ok}",
                flush=True,
            )


if __name__ == "__main__":
    a = sys.argv[1:]
    main(Path(a[0]), Path(a[1]), a[2], int(a[3]) if len(a) > 3 else 10, a[4] if len(a) > 4 else "val")
