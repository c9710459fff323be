"""What a run's stage heads say on its own trajectories' frames (docs/results.md, "An eighteenth session").

Run from the repository root::

    python docs/results/own_frames.py RUN SKILL [EVERY]

Reads every EVERY-th (default 6) of the skill's own trajectories in RUN's D (after its
random-action ones) and, on all their frames, each of the skill's stages' classifier (the share
of frames it fires on, p > 0.5: Eq. 4's reward there) and value head (mean and spread): whether
the robot's own trajectories gave Q-learning anything to learn from. First, from D's stored
truth (all of the skill's own trajectories): how many held an item at some frame,
`(grasped robot)`, and in how many frames.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import torch

from ember_tamp.learning import checkpoint
from ember_tamp.learning.dataset import EpisodeStore


def main(run: Path, skill: str, every: int) -> None:
    torch.set_num_threads(1)
    model, meta = checkpoint.load(run / "model.safetensors")
    D = EpisodeStore(run / "data", readonly=True)
    random_ones = meta.get("config", {}).get("pretrain_trajectories", 0)
    own = [e.index for e in D.entries if e.skill == skill][random_ones:]
    held = [sum("(grasped robot)" in atoms for atoms in D.record(i)["truth"]) for i in own]
    print(f"{run}: {sum(h > 0 for h in held)} of {len(own)} {skill} trajectories held an item ({sum(held)} frames)")
    obs = np.concatenate([np.array(D.obs(i)) for i in own[::every]])
    z = torch.cat([model.encode(obs[j : j + 256]) for j in range(0, len(obs), 256)])
    print(f"{run}: {len(own[::every])} of its {len(own)} {skill} trajectories, {len(z)} frames")
    for stage in model.stages_of(skill):
        with torch.no_grad():
            v, p = model.V(stage)(z).numpy(), model.success_prob(z, stage).numpy()
        print(f"  {stage}: classifier fires on {np.mean(p > 0.5):.4f}; value head {v.mean():.3f} ± {v.std():.3f}")


if __name__ == "__main__":
    a = sys.argv[1:]
    main(Path(a[0]), a[1], int(a[2]) if len(a) > 2 else 6)
