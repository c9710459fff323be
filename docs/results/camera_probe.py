"""Would nearer cameras show the items? The pixel probe on the same states seen by other cameras.

Run from the repository root::

    python docs/results/camera_probe.py STARTS STEPS SETTING [SETTING ...]

A ``SETTING`` is a field of view in degrees (the observation's four cameras, same eyes and
targets, only the projection's angle changed; the scene's is 70°) or the name of a camera
layout of ``LAYOUTS`` (the wrist camera and three fixed cameras placed elsewhere, at 70°).
From ``STARTS`` seeded starts (train objects) of each object row, ``STEPS`` uniformly random
actions; every frame is rendered once per setting and labelled with the simulator's true atoms
(privileged: a diagnosis of the images, never training). For each setting,
``probe_latent.probe_pixels`` (a CNN fitted to the true labels of three quarters of the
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
#: Fixed cameras (eye, target) placed about 0.4-0.5 m from what they watch (the scene's are
#: 0.45-0.95 m away), beside the wrist camera: the desk's item region seen from the robot's
#: right, the cabinet from above the robot's left, the two drawers from the chest's left end.
LAYOUTS = {
    "near": {
        "desk": ((0.32, -0.42, 0.32), (0.32, -0.05, 0.0)),
        "cabinet": ((0.12, 0.18, 0.50), (0.30, 0.40, 0.10)),
        "drawers": ((0.45, 0.42, 0.38), (0.58, 0.05, 0.02)),
    },
}


def render(scene: DeskScene, proj: list[float], views: list[list[float] | None]) -> np.ndarray:
    """The wrist camera where a view is None, else that fixed view."""
    cfg = scene.cfg.cameras
    out = np.empty((len(views), cfg.height, cfg.width, 3), np.uint8)
    for i, fixed in enumerate(views):
        view = scene._wrist_view() if fixed is None else fixed
        img = p.getCameraImage(
            cfg.width, cfg.height, view, proj, renderer=p.ER_TINY_RENDERER, shadow=0,
            flags=p.ER_NO_SEGMENTATION_MASK, physicsClientId=scene.client,
        )  # fmt: skip
        out[i] = np.asarray(img[2], np.uint8).reshape(cfg.height, cfg.width, 4)[..., :3]
    return out


def cameras(scene: DeskScene, setting: str) -> tuple[list[float], list[list[float] | None]]:
    """The projection and the views (None: the wrist) of one setting."""
    c, client = scene.cfg.cameras, scene.client
    if setting in LAYOUTS:
        fixed = [p.computeViewMatrix(e, t, (0, 0, 1), physicsClientId=client) for e, t in LAYOUTS[setting].values()]
        return p.computeProjectionMatrixFOV(c.fov, 1.0, c.near, c.far, physicsClientId=client), [None, *fixed]
    proj = p.computeProjectionMatrixFOV(float(setting), 1.0, c.near, c.far, physicsClientId=client)
    return proj, [None if n == "wrist" else scene._views[n] for n in scene.cameras]


def main(starts: int, steps: int, settings: list[str]) -> None:
    space, g = ActionSpace(), torch.Generator().manual_seed(0)
    frames: dict[str, list[np.ndarray]] = {f: [] for f in settings}
    labels, episode = [], []
    with DeskScene() as scene:
        setups = {f: cameras(scene, f) for f in settings}
        for r, row in enumerate(ROWS):
            for k in range(starts):
                samplers.sample_skill(scene, row, np.random.default_rng([7, r, k]), "train")
                for t in range(steps + 1):
                    if t:
                        scene.step(space.sample(1, g)[0].numpy())
                    for f in settings:
                        frames[f].append(render(scene, *setups[f]))
                    labels.append(frozenset(truth.ground_truth(scene)))
                    episode.append(r * starts + k)
    held_out = torch.from_numpy(np.array(episode) % 4 == 3)
    print(f"{len(labels)} frames of {len(ROWS) * starts} trajectories; a quarter held out")
    names = [f if f in LAYOUTS else f"{float(f):.0f}°" for f in settings]
    print("| atom | positives / judged | " + " | ".join(f"CNN on the pixels, {n}" for n in names) + " |")
    print("|---" * (2 + len(settings)) + "|")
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
        for f in settings:
            res = probe_pixels(np.stack(frames[f]), holds, train, test)
            cells.append(f"{res['f1']:.2f} (P {res['precision']:.2f}, R {res['recall']:.2f})")
        counts = f"{int(holds[judged].sum())}/{int(judged.sum())}"
        print(f"| `{b.atom}` | {counts} | " + " | ".join(cells) + " |", flush=True)


if __name__ == "__main__":
    main(int(sys.argv[1]), int(sys.argv[2]), sys.argv[3:])
