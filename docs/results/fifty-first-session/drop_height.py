"""Whether the upright marker drops into the holder when the hand opens over it at a given height.

The fifty-first session's learned insert-marker hands hover 15-24 cm above the holder's base and
do not come lower. For N insert-marker training starts (training objects, seed 0) and each hand
height H (cm above the holder's base): the scripted re-orientation, the hand moved over the
holder's centre at H (the oracle's motion, aiming the marker's lower end), in a straight line
from where the re-orientation left it or, with ``above``, first to 22 cm over the centre and then
down, as the oracle comes; then opened for 15 steps. Prints, per height, the insertions by the
simulator's truth. A probe of the world: it trains nothing. Run from the repository root:
    python docs/results/fifty-first-session/drop_height.py N [above] H1 H2 ...
"""

from __future__ import annotations

import sys

import numpy as np

from sim import oracle, samplers, truth
from sim.scene import DeskScene

ABOVE = 22.0  # cm over the holder's base: where ``above`` first brings the hand


def main(n: int, heights: list[float], above: bool = False) -> None:
    with DeskScene() as scene:
        for h in heights:
            inserted = 0
            for i in range(n):
                start = samplers.sample_skill(scene, "insert-marker", np.random.default_rng(i))
                for _ in oracle.reorient_marker(scene):
                    pass
                if scene.grasp is None:
                    continue
                marker = scene.items[scene.grasp.item]
                ends = oracle._shape(scene, marker.name)
                tip = ends[np.argmin(ends[:, 2])]
                ee, _ = scene.ee_pose()
                hpos, _ = scene.pose(scene.holder)
                aim = hpos + np.array([ee[0] - tip[0], ee[1] - tip[1], 0.0])
                for z in ([ABOVE] if above else []) + [h]:
                    target = np.array([aim[0], aim[1], hpos[2] + z / 100])
                    oracle.run(scene, oracle.go(scene, target, scene.target_yaw, oracle.CLOSE, tol=0.004, speed_cm=2.0))
                oracle.run(scene, oracle.wait(scene, 15, oracle.OPEN))
                inserted += truth.inserted(scene, start.targets[0])
            way = f", from {ABOVE:.0f} cm above" if above else ""
            print(f"hand {h:.0f} cm above the holder's base{way}: {inserted} of {n} inserted")


if __name__ == "__main__":
    above = sys.argv[2:3] == ["above"]
    main(int(sys.argv[1]), [float(x) for x in sys.argv[2 + above :]], above)
