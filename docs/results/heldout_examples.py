"""Does a grasp classifier read held-out successes? Fit Eq. 3 offline and look (docs/results.md, "A ninth session").

Run from the repository root::

    python docs/results/heldout_examples.py WEIGHTS RUN SKILL STAGE TRAIN_FOLDER HELDOUT_FOLDER N [NOISE ...]

On the shared encoder of WEIGHTS: a fresh head of f_R's shape is fitted by Eq. 3
(``losses.classifier_head_loss``) with the first N example images of TRAIN_FOLDER as positives
and the frames of SKILL's own trajectories in RUN's D as negatives (as ``head_data: skill``
trains it), 2 400 updates of 32 + 32 (what 120 trajectories × J = 20 give a skill), for each
NOISE (std of Gaussian noise on both sides' latents; 0 by default). It reports the share read
as success (p > 0.5) of: the training examples, the examples of HELDOUT_FOLDER (other objects
and starts), D's frames in which an item is held, and D's other frames (the last two by the
simulator's truth recorded beside D, for evaluation only). WEIGHTS' own head for STAGE is
reported the same way.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import torch

from ember_tamp.learning import checkpoint, losses
from ember_tamp.learning.dataset import EpisodeStore
from ember_tamp.learning.models import LatentHead
from sim.examples import load_examples


def rate(head: torch.nn.Module, z: torch.Tensor) -> float:
    with torch.no_grad():
        return round(float((torch.sigmoid(head(z)) > 0.5).float().mean()), 3) if len(z) else float("nan")


def main(argv: list[str]) -> dict[str, object]:
    weights, run, skill, stage, train_dir, held_dir, n = argv[:7]
    noises = [float(x) for x in argv[7:]] or [0.0]
    model, _ = checkpoint.load(Path(weights))
    cfg = model.cfg
    with torch.no_grad():
        z_train = model.encode(load_examples(Path(train_dir), len(cfg.cameras))[: int(n)], skill)
        z_held = model.encode(load_examples(Path(held_dir), len(cfg.cameras)), skill)
        D = EpisodeStore(Path(run) / "data", readonly=True)
        z_d, held = [], []
        for e in D.entries:
            if e.skill == skill:
                z_d.append(model.encode(np.array(D.obs(e.index)), skill))
                held += ["(grasped robot)" in atoms for atoms in D.record(e.index)["truth"]]
    zd, mask = torch.cat(z_d), torch.tensor(held)
    out: dict[str, object] = {
        "examples": len(z_train), "heldout": len(z_held), "D_frames": len(zd), "D_held": int(mask.sum())
    }  # fmt: skip

    def report(head: torch.nn.Module) -> dict[str, float]:
        return {"train": rate(head, z_train), "heldout": rate(head, z_held),
                "D_held": rate(head, zd[mask]), "D_other": rate(head, zd[~mask])}  # fmt: skip

    out["shipped head"] = report(model.R(f"{skill}/{stage}"))
    gen = torch.Generator().manual_seed(0)
    for noise in noises:
        torch.manual_seed(0)
        head = LatentHead(zd.shape[1], cfg.hidden, cfg.head_layers, with_action=False)
        opt = torch.optim.Adam(head.parameters(), lr=cfg.lr)
        for _ in range(2400):
            pos = z_train[torch.randint(len(z_train), (32,), generator=gen)]
            neg = zd[torch.randint(len(zd), (32,), generator=gen)]
            if noise:
                pos, neg = pos + noise * torch.randn_like(pos), neg + noise * torch.randn_like(neg)
            loss = losses.classifier_head_loss(head, pos, neg)
            opt.zero_grad()
            loss.backward()
            opt.step()
        out[f"fresh head, noise {noise}"] = report(head)
    return out


if __name__ == "__main__":
    print(json.dumps(main(sys.argv[1:])))
