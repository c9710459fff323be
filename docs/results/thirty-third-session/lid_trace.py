"""One learned open-cabinet trial, step by step: the lid's angle, the gripper, the hand from the bar.

Run from the repository root::

    python docs/results/thirty-third-session/lid_trace.py WEIGHTS SKILL_FILE TRIAL

The trial is `eval skills`' validation trial TRIAL (seed 0) of the open-cabinet row, run for its
full 100 steps (`run_learned`, never stopped by its classifier). Printed every tenth step, and
every step the lid is more than 0.05 rad below shut. The angle and the hand's offset from the
bar are the simulator's truth, read for this report only.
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


def main(weights: Path, skill_file: Path, trial: int) -> None:
    torch.set_num_threads(1)
    model = checkpoint.load(weights)[0]
    spec = load_skills(skill_file)[start_action("open-cabinet")]
    seed = trial_seed(0, samplers.SKILL_ROWS.index("open-cabinet"), trial, "val")
    with DeskScene(cameras=tuple(model.cfg.cameras)) as scene:
        samplers.sample_skill(scene, "open-cabinet", np.random.default_rng(seed), "val")

        def look(t: int, _policy: object) -> None:
            q = scene.location_q("cabinet")
            if q < -0.05 or t % 10 == 0:
                held = scene.grasp is not None and scene.grasp.handle == "cabinet"
                off = 100 * (scene.ee_pose()[0] - oracle.handle_point(scene, "cabinet"))
                print(
                    f"step {t:3d}: lid {q:+.2f} rad, bar {'held' if held else 'not held'}, "
                    f"gripper {'shut' if scene.gripper else 'open'}, hand - bar {np.round(off, 1).tolist()} cm"
                )

        run_learned(scene, model, spec, "ember", model.cfg.H_test, seed, None, False, look)


if __name__ == "__main__":
    main(Path(sys.argv[1]), Path(sys.argv[2]), int(sys.argv[3]))
