"""Which stage of a learned open or close skill acts, frame by frame (docs/journal.md, "A forty-seventh session").

Run from the repository root::

    python docs/results/forty-seventh-session/stage_trace.py WEIGHTS SKILL TRIALS SPLIT [told]

SKILL's first row runs from `eval skills`' seeded starts (seed 0) for its full 100 steps, never
stopped (`run_learned`, as `eval skills` runs it), its stages read by its own classifiers, or
with ``told`` by the simulator's truth of each stage's condition (`reward: truth`'s diagnostic:
privileged, never a skill's input). Per trial it prints on how many of the 101 frames each stage
acted, the door's (a drawer's slide's) greatest value and its last, and the simulator's verdict.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import torch

from ember_tamp.evaluation import judge_skill, run_learned, trial_seed
from ember_tamp.learning import checkpoint
from ember_tamp.planning.domain import load_domain
from ember_tamp.skillspec import load_skills
from sim import samplers
from sim.scene import DeskScene


def main(weights: Path, skill: str, trials: int, split: str, told: bool) -> None:
    torch.set_num_threads(1)
    model = checkpoint.load(weights)[0]
    spec = load_skills(Path("skills"))[skill]
    domain = load_domain(Path("domain/ember.pddl"))
    row = spec.rows[0]
    where = row.partition("-")[2]
    index = samplers.SKILL_ROWS.index(row)
    wins = 0
    with DeskScene(cameras=tuple(model.cfg.cameras)) as scene:
        for i in range(trials):
            seed = trial_seed(0, index, i, split)
            start = samplers.sample_skill(scene, row, np.random.default_rng(seed), split)
            assert start.action is not None
            acting: list[int] = []
            opened: list[float] = []

            def record(_t: int, policy: object, acting: list[int] = acting, opened: list[float] = opened) -> None:
                acting.append(policy.k)  # type: ignore[attr-defined]
                opened.append(scene.location_q(where))

            run_learned(scene, model, spec, "ember", 100, seed, None, False, record, told=told)
            ok = judge_skill(domain, start.action, start.targets, scene)
            wins += ok
            frames = np.bincount(acting, minlength=len(spec.stages)).tolist()
            ends = f"{where} at most {max(opened):.2f}, {opened[-1]:.2f} at the end"
            print(f"#{i} frames per stage {frames}; {ends}; success {ok}")
    print(f"{skill} ({split}, stages {'told' if told else 'read by its classifiers'}): {wins}/{trials}")


if __name__ == "__main__":
    a = sys.argv[1:]
    main(Path(a[0]), a[1], int(a[2]), a[3], len(a) > 4 and a[4] == "told")
