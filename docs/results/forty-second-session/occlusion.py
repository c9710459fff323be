"""How much of the cabinet's door the cameras see while the scripted solution closes it (a world check).

Run from the repository root: ``python docs/results/forty-second-session/occlusion.py [TRIALS]``. The
oracle's close-cabinet runs from seeded validation starts (``eval skills``' seeds, seed 0); at its
start, when the hand first comes within 10 cm of the bar (the reaching stage), when it holds the
bar, and when the door is first under 1.35 rad (the tipped stage), each of the four cameras counts
the pixels of the door and its bar (PyBullet's segmentation mask, ``DeskScene.segmentation``,
read for this report only; the learner sees RGB alone). The simulator's truth; nothing learned runs.
"""

from __future__ import annotations

import sys

import numpy as np

from ember_tamp.evaluation import trial_seed
from sim import oracle, samplers, stages
from sim.scene import DeskScene

MOMENTS = ("start", "within 10 cm", "bar held", "tipped")


def door_pixels(scene: DeskScene) -> list[int]:
    """Per camera, the pixels showing the door or its bar."""
    bodies, links = scene.segmentation()
    door = (bodies == scene.furniture) & np.isin(links, [scene.links["cabinet"], scene.links["cabinet-handle"]])
    return [int(n) for n in door.sum(axis=(1, 2))]


def main(trials: int) -> None:
    index = samplers.SKILL_ROWS.index("close-cabinet")
    seen: dict[str, list[list[int]]] = {m: [] for m in MOMENTS}
    with DeskScene() as scene:
        for i in range(trials):
            rng = np.random.default_rng(trial_seed(0, index, i, "val"))
            start = samplers.sample_skill(scene, "close-cabinet", rng, "val")
            assert start.action is not None
            marks: dict[str, list[int]] = {"start": door_pixels(scene)}

            def look(_: object, marks: dict[str, list[int]] = marks) -> None:
                if "within 10 cm" not in marks and stages.holds(scene, "near-handle cabinet 10"):
                    marks["within 10 cm"] = door_pixels(scene)
                if "bar held" not in marks and stages.holds(scene, "holding-handle cabinet"):
                    marks["bar held"] = door_pixels(scene)
                if "tipped" not in marks and stages.holds(scene, "below cabinet 1.35"):
                    marks["tipped"] = door_pixels(scene)

            oracle.run(scene, oracle.ORACLES[start.action](scene, start.targets), 150, on_step=look)
            for m in MOMENTS:
                if m in marks:
                    seen[m].append(marks[m])
    print(f"door and bar pixels per camera ({', '.join(scene.cameras)}), median over {trials} scripted closings:")
    for m in MOMENTS:
        if seen[m]:
            med = np.median(np.array(seen[m]), axis=0)
            print(
                f"  {m:>13} ({len(seen[m])} trials): "
                + ", ".join(f"{c} {v:.0f}" for c, v in zip(scene.cameras, med, strict=True))
            )


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 10)
