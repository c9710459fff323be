"""One learned trial, step by step: the cabinet lid's angle, the gripper, the hand from the lid's bar.

Run from the repository root::

    python docs/results/thirty-third-session/lid_trace.py WEIGHTS SKILLS TRIAL [ROW [SPLIT]]

The trial is `eval skills`' trial TRIAL (seed 0) of ROW (default open-cabinet) on SPLIT (default
val), run for its full 100 steps (`run_learned`, never stopped by its classifier); SKILLS is the
skill files' folder or one skill's file. Printed every tenth step, every step the lid is more
than 0.05 rad below shut, and at the end the lowest angle. The angle and the hand's offset from
the bar are the simulator's truth, read for this report only.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import torch

from ember_tamp.evaluation import run_learned, start_action, trial_seed
from ember_tamp.learning import checkpoint
from ember_tamp.skillspec import load_skills
from sim import oracle, samplers
from sim.scene import DeskScene


def main(weights: Path, skills: Path, trial: int, row: str, split: str) -> None:
    torch.set_num_threads(1)
    model = checkpoint.load(weights)[0]
    spec = load_skills(skills)[start_action(row)]
    seed = trial_seed(0, samplers.SKILL_ROWS.index(row), trial, split)
    lowest = [0.0]
    with DeskScene(cameras=tuple(model.cfg.cameras)) as scene:
        samplers.sample_skill(scene, row, np.random.default_rng(seed), split)

        def look(t: int, _policy: object) -> None:
            q = scene.location_q("cabinet")
            lowest[0] = min(lowest[0], q)
            if q < -0.05 or t % 10 == 0:
                held = scene.grasp is not None and scene.grasp.handle == "cabinet"
                off = 100 * (scene.ee_pose()[0] - oracle.handle_point(scene, "cabinet"))
                print(
                    f"step {t:3d}: lid {q:+.2f} rad, bar {'held' if held else 'not held'}, "
                    f"gripper {'shut' if scene.gripper else 'open'}, hand - bar {np.round(off, 1).tolist()} cm"
                )

        run_learned(scene, model, spec, "ember", model.cfg.H_test, seed, None, False, look)
    print(f"{row} {split} trial {trial}: the lid's lowest {lowest[0]:+.3f} rad")


if __name__ == "__main__":
    a = [*sys.argv[1:], "", ""]
    main(Path(a[0]), Path(a[1]), int(a[2]), a[3] or "open-cabinet", a[4] or "val")
