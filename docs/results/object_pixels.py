"""How many pixels of each camera an item covers, at the object skills' starts (docs/results.md).

Run from the repository root::

    python docs/results/object_pixels.py [STARTS]

For each object skill row (grasp, place, insert), ``STARTS`` seeded test-object starts (default
10) are sampled as ``eval skills`` samples them, and each camera is rendered once more with
PyBullet's segmentation mask (the same view and projection as the observation) to count the
pixels of the 64×64 image that show an item (an object or the marker). Privileged (the mask is
the simulator's); a measurement of the scene, not of any model.
"""

from __future__ import annotations

import sys

import numpy as np

from sim import samplers
from sim.scene import DeskScene

ROWS = [
    "grasp-from-desk/single", "grasp-from-desk/clutter", "grasp-from-left-drawer/single",
    "grasp-from-right-drawer/single",
    "place-on-desk", "place-in-cabinet", "place-in-left-drawer", "place-in-right-drawer", "insert-marker",
]  # fmt: skip
CAMERAS = ("wrist", "left-shoulder", "right-shoulder", "left-waist", "right-waist")


def bodies_seen(scene: DeskScene, name: str) -> np.ndarray:
    """The body each pixel of camera ``name`` shows (-1 for none), by the segmentation mask."""
    return scene.segmentation((name,))[0][0]


def item_pixels(scene: DeskScene) -> dict[str, int]:
    """Pixels per camera showing any item, by the segmentation mask."""
    bodies = [i.body for i in scene.items.values()]
    return {name: int(np.isin(bodies_seen(scene, name), bodies).sum()) for name in CAMERAS}


def main(starts: int) -> None:
    print("| row | " + " | ".join(f"`{c}`" for c in CAMERAS) + " |")
    print("|---" * (1 + len(CAMERAS)) + "|")
    with DeskScene(cameras=CAMERAS) as scene:
        for row in ROWS:
            per = {c: [] for c in CAMERAS}  # type: dict[str, list[int]]
            for k in range(starts):
                samplers.sample_skill(scene, row, np.random.default_rng([0, k]), "test")
                for c, n in item_pixels(scene).items():
                    per[c].append(n)
            cells = [f"{np.median(v):.0f} ({min(v)}-{max(v)})" for v in per.values()]
            print(f"| {row} | " + " | ".join(cells) + " |", flush=True)


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 10)
