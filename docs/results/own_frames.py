"""What a run's stage heads say on its own trajectories' frames (docs/results.md, sessions 18-19).

Run from the repository root::

    python docs/results/own_frames.py RUN SKILL [EVERY]

Reads every EVERY-th (default 6) of the skill's own trajectories in RUN's D (after its
random-action ones) and, on all their frames, each of the skill's stages' classifier (the share
of frames it fires on, p > 0.5: Eq. 4's reward there) and value head (mean and spread): whether
the robot's own trajectories gave Q-learning anything to learn from. First, from D's stored
truth (all of the skill's own trajectories): how many held an item at some frame,
`(grasped robot)`, and in how many frames. Where D also recorded which stages truly held at
each frame (`info["stages"]`, runs since the nineteenth session), each stage's figures are
split: on the frames where it truly held (the classifier's recall on the robot's own frames)
and on the rest (its false positives).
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
    records = [D.record(i) for i in own]
    held = [sum("(grasped robot)" in atoms for atoms in r["truth"]) for r in records]
    true = sum(bool(r["info"].get("true")) for r in records)
    print(f"{run}: {sum(h > 0 for h in held)} of {len(own)} {skill} trajectories held an item ({sum(held)} frames)")
    print(f"{run}: {true} of {len(own)} succeeded by the simulator's judgement")
    read = own[::every]
    obs = np.concatenate([np.array(D.obs(i)) for i in read])
    z = torch.cat([model.encode(obs[j : j + 256], skill) for j in range(0, len(obs), 256)])
    print(f"{run}: {len(read)} of its {len(own)} {skill} trajectories, {len(z)} frames")
    reached = [r["info"].get("stages") for r in records[::every]]
    for stage in model.stages_of(skill):
        with torch.no_grad():
            v, p = model.V(stage)(z).numpy(), model.success_prob(z, stage).numpy()
        print(f"  {stage}: classifier fires on {np.mean(p > 0.5):.4f}; value head {v.mean():.3f} ± {v.std():.3f}")
        if any(r is None for r in reached):
            continue
        name = stage.split("/", 1)[1]
        held_here = np.array([name in frame for r in reached for frame in r])
        for label, mask in (("truly holds", held_here), ("does not", ~held_here)):
            if not mask.any():
                print(f"    {label}: 0 frames")
                continue
            print(
                f"    {label}: {mask.sum()} frames ({mask.mean():.4f}); fires on {np.mean(p[mask] > 0.5):.3f}, "
                f"p {np.median(p[mask]):.3f} median; value head {v[mask].mean():.3f} ± {v[mask].std():.3f}"
            )


if __name__ == "__main__":
    a = sys.argv[1:]
    main(Path(a[0]), a[1], int(a[2]) if len(a) > 2 else 6)
