"""Would nearer cameras show the items? The pixel probe on the same states at two fields of view.

Run from the repository root::

    python docs/results/camera_probe.py STARTS STEPS FOV [FOV ...]

From ``STARTS`` seeded starts (train objects) of each object row, ``STEPS`` uniformly random
actions; every frame is rendered once per field of view (the observation's four cameras, same
eyes and targets, only the projection's angle changed; the scene's is 70°) and labelled with the
simulator's true atoms (privileged: a diagnosis of the images, never training). For each field
of view, ``probe_latent.probe_pixels`` (a CNN fitted to the true labels of three quarters of the
trajectories) is tested on the rest: what each set of images shows of the object atoms.
"""

from __future__ import annotations

import sys

import numpy as np
import pybullet as p
import torch
from probe_latent import probe_pixels

from ember_tamp.grounding.audit import visible
from ember_tamp.grounding.registry import load_registry
from ember_tamp.learning.models import ActionSpace
from sim import samplers, truth
from sim.scene import DeskScene

ROWS = (
    "grasp-from-desk/single", "grasp-from-desk/clutter", "grasp-from-left-drawer/single",
    "grasp-from-right-drawer/single", "place-on-desk", "place-in-left-drawer", "place-in-right-drawer",
    "place-in-cabinet",
)  # fmt: skip
ATOMS = ("(grasped robot)", "(at ? desk)", "(at ? left-drawer)", "(at ? right-drawer)", "(at ? cabinet)")


def render(scene: DeskScene, proj: list[float]) -> np.ndarray:
    cfg = scene.cfg.cameras
    out = np.empty((len(scene.cameras), cfg.height, cfg.width, 3), np.uint8)
    for i, name in enumerate(scene.cameras):
        view = scene._wrist_view() if name == "wrist" else scene._views[name]
        img = p.getCameraImage(
            cfg.width, cfg.height, view, proj, renderer=p.ER_TINY_RENDERER, shadow=0,
            flags=p.ER_NO_SEGMENTATION_MASK, physicsClientId=scene.client,
        )  # fmt: skip
        out[i] = np.asarray(img[2], np.uint8).reshape(cfg.height, cfg.width, 4)[..., :3]
    return out


def main(starts: int, steps: int, fovs: list[float]) -> None:
    space, g = ActionSpace(), torch.Generator().manual_seed(0)
    frames: dict[float, list[np.ndarray]] = {f: [] for f in fovs}
    labels, episode = [], []
    with DeskScene() as scene:
        c = scene.cfg.cameras
        projs = {f: p.computeProjectionMatrixFOV(f, 1.0, c.near, c.far, physicsClientId=scene.client) for f in fovs}
        for r, row in enumerate(ROWS):
            for k in range(starts):
                samplers.sample_skill(scene, row, np.random.default_rng([7, r, k]), "train")
                for t in range(steps + 1):
                    if t:
                        scene.step(space.sample(1, g)[0].numpy())
                    for f in fovs:
                        frames[f].append(render(scene, projs[f]))
                    labels.append(frozenset(truth.ground_truth(scene)))
                    episode.append(r * starts + k)
    held_out = torch.from_numpy(np.array(episode) % 4 == 3)
    print(f"{len(labels)} frames of {len(ROWS) * starts} trajectories; a quarter held out")
    print("| atom | positives / judged | " + " | ".join(f"CNN on the pixels, {f:.0f}°" for f in fovs) + " |")
    print("|---" * (2 + len(fovs)) + "|")
    for b in load_registry():
        if b.atom not in ATOMS:
            continue
        judged = torch.tensor([visible(b.atom, t) for t in labels])
        holds = torch.tensor([any(b.matches(a) for a in t) for t in labels])
        train = torch.nonzero(judged & ~held_out).squeeze(1)
        test = torch.nonzero(judged & held_out).squeeze(1)
        if holds[train].sum() < 2 or (~holds[train]).sum() < 2 or holds[test].sum() < 1:
            print(f"| `{b.atom}` | {int(holds[judged].sum())}/{int(judged.sum())} | too few to probe |")
            continue
        cells = []
        for f in fovs:
            res = probe_pixels(np.stack(frames[f]), holds, train, test)
            cells.append(f"{res['f1']:.2f} (P {res['precision']:.2f}, R {res['recall']:.2f})")
        counts = f"{int(holds[judged].sum())}/{int(judged.sum())}"
        print(f"| `{b.atom}` | {counts} | " + " | ".join(cells) + " |", flush=True)


if __name__ == "__main__":
    main(int(sys.argv[1]), int(sys.argv[2]), [float(x) for x in sys.argv[3:]])
