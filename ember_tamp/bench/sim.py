"""``ember-tamp bench sim``: control steps per second of the desk scene.

One control step is what a skill pays per action: inverse kinematics, the physics substeps and
the renders of the observation's cameras. The scene is timed with low-poly visuals (the Panda
drawn with its collision meshes) against the stock Panda meshes, in the same run, and with two
worker processes stepping scenes of their own.
"""

from __future__ import annotations

import multiprocessing as mp
import time
from typing import Any

import numpy as np

ROW = "grasp-from-desk/clutter"


def _steps_per_s(low_poly: bool, steps: int, seed: int = 0) -> float:
    from sim.samplers import sample_skill
    from sim.scene import DeskScene

    with DeskScene(low_poly=low_poly) as scene:
        rng = np.random.default_rng(seed)
        sample_skill(scene, ROW, rng, "train")
        t, w = scene.cfg.robot.max_translation_cm, scene.cfg.robot.max_rotation
        actions = rng.uniform([-t, -t, -t, -w, 0], [t, t, t, w, 1], size=(steps, 5))
        scene.step(actions[0])
        scene.render()
        t0 = time.perf_counter()
        for a in actions:
            scene.step(a)
            scene.render()
        return steps / (time.perf_counter() - t0)


def _worker(args: tuple[int, int]) -> float:
    steps, seed = args
    return _steps_per_s(True, steps, seed)


def run(steps: int = 200, workers: int = 2) -> dict[str, Any]:
    """Time the three configurations; return the report ``bench sim`` prints."""
    fast = _steps_per_s(True, steps)
    naive = _steps_per_s(False, max(steps // 4, 20))
    # Each worker times its own stepping while all of them run at once; the throughput is the
    # sum (process start-up and scene building are not control steps, and are left out).
    ctx = mp.get_context("fork")
    with ctx.Pool(workers) as pool:
        parallel = sum(pool.map(_worker, [(steps, i) for i in range(workers)]))
    from sim.config import load_config

    cfg = load_config()
    return {
        "control_steps_per_s": round(fast, 1),
        "naive_control_steps_per_s": round(naive, 1),
        "speedup": round(fast / naive, 1),
        f"control_steps_per_s_{workers}_workers": round(parallel, 1),
        "cameras": len(cfg.cameras.default),
        "substeps": cfg.physics.substeps,
        "renderer": "tiny (CPU), no shadows",
    }
