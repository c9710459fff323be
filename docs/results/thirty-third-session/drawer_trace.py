"""How far a learned close or open trial leaves its drawer (or door), every step.

Run from the repository root::

    python docs/results/thirty-third-session/drawer_trace.py ROW TRIAL [TRIAL ...]

Each is `eval skills`' test trial (seed 0) of ROW with the shipped weights and skills, run for its
full 100 steps (`run_learned`, never stopped by its classifier). Printed: the location's least
and last opening (m, or rad for the cabinet), the first step it was shut, and any step it jumped
more than 2 cm out from shut (a joint limit's correction). The opening is the simulator's truth,
read for this report only.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

import numpy as np
import torch

from ember_tamp.evaluation import run_learned, start_action, trial_world
from ember_tamp.learning import checkpoint
from ember_tamp.skillspec import load_skills


def main(row: str, trials: list[int]) -> None:
    torch.set_num_threads(1)
    model = checkpoint.load(Path("weights/ember.safetensors"))[0]
    skills = load_skills(Path("skills"))
    where = row.partition("-")[2]
    for i in trials:
        with trial_world(row, i, "test", 0, tuple(model.cfg.cameras)) as (scene, _start, seed):
            qs = [scene.location_q(where)]

            def look(_t: int, _policy: object, qs: list[float] = qs, scene: Any = scene) -> None:
                qs.append(scene.location_q(where))

            run_learned(scene, model, skills[start_action(row)], "ember", model.cfg.H_test, seed, None, False, look)
            q = np.array(qs)
            shut = next((t for t, x in enumerate(q) if x < 0.015), "-")
            jumps = [t for t in range(1, len(q)) if q[t - 1] < 0.005 and q[t] - q[t - 1] > 0.02]
            print(f"{row} test trial {i}: least {q.min():.3f}, last {q[-1]:.3f}, first shut {shut}, jumps out {jumps}")


if __name__ == "__main__":
    main(sys.argv[1], [int(t) for t in sys.argv[2:]])
