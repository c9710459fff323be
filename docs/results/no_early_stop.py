"""Table 1 rows with the success detector switched off: does the Q-function reach the goal at all.

Run from the repository root::

    python docs/results/no_early_stop.py WEIGHTS [TRIALS [METHOD [ROW,ROW...]]]

Each row's learned skill (fast MPC, the eval's seeded starts on test objects) runs its full 100
steps, never stopped by its own classifier; success is judged by the simulator at the end. This
separates what the Q-functions learned from what the final-stage classifiers detect (in `eval
skills` a skill stops at the first frame its classifier calls a success). Beside each row it
prints, per trial, the step at which that first belief came (``-`` for never). Its figures in
docs/results.md predate the twenty-second session, when test trials were seeded ``(0, row, i)``
(``evaluation.trial_seed`` since); rerun, it meets today's test trials.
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

ROWS = (
    "place-on-desk",
    "place-in-cabinet",
    "place-in-left-drawer",
    "place-in-right-drawer",
    "close-left-drawer",
    "close-right-drawer",
)


def main(weights: Path, trials: int, method: str = "ember", rows: tuple[str, ...] = ROWS) -> None:
    torch.set_num_threads(1)
    model = checkpoint.load(weights)[0]
    skills, domain = load_skills(), load_domain(Path("domain/ember.pddl"))
    with DeskScene(cameras=tuple(model.cfg.cameras)) as scene:
        for row in rows:
            index, wins, believed = samplers.SKILL_ROWS.index(row), 0, []
            for i in range(trials):  # the starts and policy seeds of `eval skills --seed 0`
                seed = trial_seed(0, index, i, "test")
                start = samplers.sample_skill(scene, row, np.random.default_rng(seed), "test")
                spec = skills[row.split("/")[0]]
                first = run_learned(scene, model, spec, method, model.cfg.H_test, seed, None, stop_when_believed=False)
                believed.append("-" if first is None else str(first))
                assert start.action is not None
                wins += judge_skill(domain, start.action, start.targets, scene)
            print(f"{row}: {wins}/{trials}; first believed success at step {', '.join(believed)}", flush=True)


if __name__ == "__main__":
    args = sys.argv[1:]
    main(
        Path(args[0]),
        int(args[1]) if len(args) > 1 else 5,
        args[2] if len(args) > 2 else "ember",
        tuple(args[3].split(",")) if len(args) > 3 else ROWS,
    )
