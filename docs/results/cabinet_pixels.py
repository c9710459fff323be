"""How many pixels of each camera show an item in the open cabinet once the arm is home.

Run from the repository root::

    python docs/results/cabinet_pixels.py [STARTS] [SPLIT]

For ``STARTS`` seeded place-in-cabinet starts (default 10, validation objects by default) the
oracle places the item and the arm goes home (``oracle.arm_reset``), as before the executive
grounds; then, for every camera of the scene (the four observed and right-waist), the pixels of
the 64×64 image showing the placed item (PyBullet's segmentation mask, privileged: a measure of
the scene, not of a model), at the skill's end (hand beside the item) and at home.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from sim import oracle, samplers, truth
from sim.scene import DeskScene

sys.path.insert(0, str(Path(__file__).parent))
from object_pixels import CAMERAS, bodies_seen


def pixels(scene: DeskScene, body: int) -> dict[str, int]:
    return {name: int((bodies_seen(scene, name) == body).sum()) for name in CAMERAS}


def main(starts: int, split: str) -> None:
    at: dict[str, dict[str, list[int]]] = {"end": {c: [] for c in CAMERAS}, "home": {c: [] for c in CAMERAS}}
    placed = 0
    with DeskScene(cameras=CAMERAS) as scene:
        for k in range(starts):
            start = samplers.sample_skill(scene, "place-in-cabinet", np.random.default_rng([0, k]), split)
            (item,) = start.targets
            oracle.run(scene, oracle.ORACLES["place-in-cabinet"](scene, start.targets), 100)
            end = pixels(scene, scene.items[item].body)
            for a in oracle.arm_reset(scene):
                scene.step(a)
            if f"(at {item} cabinet)" not in truth.ground_truth(scene):
                continue
            placed += 1
            for c, n in end.items():
                at["end"][c].append(n)
            for c, n in pixels(scene, scene.items[item].body).items():
                at["home"][c].append(n)
    print(f"{placed} of {starts} {split} starts placed in the cabinet; median (min-max) pixels of the item")
    print("| where | " + " | ".join(f"`{c}`" for c in CAMERAS) + " |")
    print("|---" * (1 + len(CAMERAS)) + "|")
    for where, per in at.items():
        cells = [f"{np.median(v):.0f} ({min(v)}-{max(v)})" if v else "—" for v in per.values()]
        print(f"| {where} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 10, sys.argv[2] if len(sys.argv) > 2 else "val")
