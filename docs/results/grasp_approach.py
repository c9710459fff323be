"""Does a learned grasp bring the open hand to an item? (docs/results.md, "A seventeenth session").

Run from the repository root::

    python docs/results/grasp_approach.py WEIGHTS SKILLS_DIR ROW [TRIALS [SPLIT]]

The row's learned skill runs from `eval skills`' seeded starts (seed 0) for its full 100 steps,
each trial in a fresh world, never stopped by its classifier. Per trial, from the simulator's
truth (read for this report only, never by the policy): the steps at which the open gripper
straddles an item at grasping height (the `around-object` stage's own condition), the steps it
closed there, the steps an item was held, the hand's lowest height, its horizontal distance to
the nearest item at the start, at its closest, at its closest while low (under 8 cm) and at the
end, the gripper's flip rate, the stage its classifiers reached and the verdict at step 100.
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
from sim import samplers, stages, truth
from sim.scene import DeskScene


def main(weights: Path, skills_dir: Path, row: str, trials: int, split: str) -> None:
    torch.set_num_threads(1)
    model = checkpoint.load(weights)[0]
    skills, domain = load_skills(skills_dir), load_domain(Path("domain/ember.pddl"))
    spec = skills[start_action(row)]
    cfg = skill_config(spec, model.cfg.model_copy(update={"method": "ember"}))
    site = start_action(row).removeprefix("grasp-from-")
    index = samplers.SKILL_ROWS.index(row)
    reached = closed_there = held_any = 0
    for i in range(trials):
        with DeskScene(cameras=tuple(model.cfg.cameras)) as scene:
            trial = trial_seed(0, index, i, split)
            start = samplers.sample_skill(scene, row, np.random.default_rng(trial), split)
            seed = executor_seed(trial)
            policy = EmberPolicy(model, skill_stages(spec, cfg), cfg, ActionSpace(), seed=seed, grip=scene.gripper)
            around, closing, held, heights, dist, low, grips = [], [], [], [], [], [], []
            for _ in range(cfg.H_test):
                a = policy.choose(policy.observe(scene.render()))
                around.append(stages.holds(scene, f"around-item {site}"))
                closing.append(around[-1] and a[4] >= 0.5)
                grips.append(float(a[4]))
                scene.step(a)
                held.append("(grasped robot)" in truth.ground_truth(scene))
                ee = scene.ee_pose()[0]
                d = min(float(np.linalg.norm(scene.pose(it.body)[0][:2] - ee[:2])) for it in scene.items.values())
                heights.append(float(ee[2]))
                dist.append(d)
                low.append(d if ee[2] < 0.08 else np.inf)
            assert start.action is not None
            ok = judge_skill(domain, start.action, start.targets, scene)
            reached += any(around)
            closed_there += any(closing)
            held_any += any(held)
            print(
                f"{row} #{i}: around an item {sum(around)} steps, closed there {sum(closing)}, held {sum(held)}; "
                f"lowest {min(heights):.3f} m; to the nearest item: start {dist[0]:.3f}, closest {min(dist):.3f}, "
                f"closest while low {min(low):.3f}, end {dist[-1]:.3f} m; flip rate "
                f"{np.mean(np.diff(grips) != 0):.2f}; stage {policy.k}; success {ok}",
                flush=True,
            )
    print(f"{row}: around an item in {reached} of {trials}, closed there {closed_there}, held {held_any}")


if __name__ == "__main__":
    a = sys.argv[1:]
    main(Path(a[0]), Path(a[1]), a[2], int(a[3]) if len(a) > 3 else 10, a[4] if len(a) > 4 else "val")
