"""The cabinet door's physics, probed (docs/results.md, "A twenty-first session", 1).

Run from the repository root::

    python docs/results/door_probe.py

Prints, with the scene as it is (check out ``sim/assets.py`` of 4795b34 for the weightless door):

- where the door ends 60 control steps after being left at each of several angles, the arm at home;
- how many of 20 close-cabinet training-style starts (``resets.approach``, 4 cm jitter) 50
  uniformly random actions leave with the door shut;
- where seed 1's grasp-from-desk reset start (no horizontal jitter) leaves the hand, and the
  door's angle then (a hand resting on the shut door's bar).

The simulator's truth throughout: this is a probe of the scene, not of anything learned.
"""

from __future__ import annotations

import numpy as np

from sim import oracle, resets, samplers, truth
from sim.scene import DeskScene


def main() -> None:
    with DeskScene() as scene:
        samplers.sample_skill(scene, "close-cabinet", np.random.default_rng(0), "train")
        for angle in (1.70, 1.65, 1.60, 1.50, 1.46, 1.44, 1.30, 1.00):
            scene.set_location("cabinet", angle)
            for _ in range(60):
                scene.step([0, 0, 0, 0, 0])
            print(f"door left at {angle:.2f} rad: {scene.location_q('cabinet'):.2f} rad 60 steps later")
        shut = 0
        for seed in range(20):
            rng = np.random.default_rng(seed)
            start = samplers.sample_skill(scene, "close-cabinet", rng, "train")
            oracle.run(scene, resets.approach(scene, "close-cabinet", start.targets, rng, 4.0, 8.0), 80)
            moves = np.random.default_rng(100 + seed)
            for _ in range(50):
                scene.step(np.r_[moves.uniform(-4, 4, 3), moves.uniform(-0.3, 0.3), moves.integers(0, 2)])
            shut += truth.shut(scene, "cabinet")
        print(f"random actions from close-cabinet's training starts: shut in {shut} of 20")
        rng = np.random.default_rng(1)
        start = samplers.sample_skill(scene, "grasp-from-desk/single", rng)
        assert start.action is not None
        oracle.run(scene, resets.approach(scene, start.action, start.targets, rng, 0.0, 8.0), 80)
        ee, _ = scene.ee_pose()
        door = scene.location_q("cabinet")
        print(f"seed 1's desk-grasp reset start: hand at {np.round(ee, 3).tolist()}, door {door:.3f} rad")


if __name__ == "__main__":
    main()
