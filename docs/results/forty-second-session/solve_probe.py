"""Where close-cabinet's reset_solve starts leave the door: per share of the scripted solution, 4 starts.

Run from the repository root: ``python docs/results/forty-second-session/solve_probe.py``. Prints (steps run,
the door's angle, the bar held) per start; the simulator's truth, for the protocol only.
"""

import numpy as np

from sim import oracle, resets, samplers
from sim.scene import DeskScene

with DeskScene(low_poly=True) as scene:
    rng = np.random.default_rng(0)
    for share in (0.1, 0.2, 0.3, 0.4, 0.5):
        out = []
        for _ in range(4):
            start = samplers.sample_skill(scene, "close-cabinet", rng, "train")
            oracle.run(scene, resets.approach(scene, start.action, start.targets, rng), 80)
            n = resets.solve_part(scene, start.action, start.targets, share, ("shut cabinet",))
            out.append((n, round(scene.location_q("cabinet"), 2), scene.grasp is not None))
        print(share, out)
