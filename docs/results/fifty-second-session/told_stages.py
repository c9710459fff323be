"""Which stage insert-marker works on over the holder, and what it does with its stages told (fifty-second session).

Runs an exported skill from TRIALS validation starts at home, as ``eval skills`` runs it
(``run_learned``, never stopped by its classifier): first with its stages read by its classifiers,
counting, at the frames where the marker is in the hand within 1.5 cm of the holder's centre
across, those on which it works on its last stage; then with its stages told by the simulator's
truth (``run_learned(told=True)``: privileged, a diagnostic), counting insertions (judged by the
truth). Run from the repository root:
    python docs/results/fifty-second-session/told_stages.py WEIGHTS SKILL_FILE TRIALS
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import torch

from ember_tamp.evaluation import judge_skill, run_learned, trial_seed
from ember_tamp.learning import checkpoint
from ember_tamp.planning.domain import load_domain
from ember_tamp.skillspec import load_skill
from sim import samplers
from sim.scene import DeskScene

SKILL = "insert-marker"


def main(weights: Path, skill_file: Path, trials: int) -> None:
    torch.set_num_threads(1)
    model = checkpoint.load(weights)[0]
    spec, domain = load_skill(skill_file), load_domain(Path("domain/ember.pddl"))
    index = samplers.SKILL_ROWS.index(SKILL)
    over = on_last = 0
    inserted: dict[bool, int] = {False: 0, True: 0}
    with DeskScene(cameras=tuple(model.cfg.cameras)) as scene:
        for told in (False, True):
            for i in range(trials):
                seed = trial_seed(0, index, i, "val")
                start = samplers.sample_skill(scene, SKILL, np.random.default_rng(seed), "val")

                def record(_t: int, policy: object, counting: bool = not told) -> None:
                    nonlocal over, on_last
                    to_holder = scene.ee_pose()[0] - scene.pose(scene.holder)[0]
                    carried = scene.grasp is not None and scene.grasp.item is not None
                    if counting and carried and float(np.linalg.norm(to_holder[:2])) < 0.015:
                        over += 1
                        on_last += policy.stage == policy.stages[-1]  # type: ignore[attr-defined]

                run_learned(scene, model, spec, "ember", model.cfg.H_test, seed, None, False, record, told=told)
                inserted[told] += judge_skill(domain, SKILL, start.targets, scene)
    print(f"{weights} with {skill_file}, {trials} validation starts from home:")
    print(f"  stages by the classifiers: inserted {inserted[False]}/{trials}; on the last stage on {on_last} of the")
    print(f"    {over} frames with the marker held within 1.5 cm of the holder's centre")
    print(f"  stages told by the truth: inserted {inserted[True]}/{trials}")


if __name__ == "__main__":
    a = sys.argv[1:]
    main(Path(a[0]), Path(a[1]), int(a[2]))
