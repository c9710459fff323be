"""How a stage's classifier (Eq. 4's reward) reads a run's own frames, where the stage truly holds and not.

Run from the repository root::

    python docs/results/thirty-fifth-session/reward_auc.py RUN SKILL STAGE

Encodes every frame of SKILL's trajectories in RUN's D (random-action ones included) with RUN's
networks and reads SKILL/STAGE's classifier on them: the share above 0.5 (Eq. 4's reward) and
above lower thresholds, among the frames where the stage truly holds and the others (D's
privileged record, read for this report only), and the chance that a true frame reads higher than
a false one (the area under the ROC curve, ties counted half).
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import torch

from ember_tamp.learning import checkpoint
from ember_tamp.learning.dataset import EpisodeStore


@torch.no_grad()
def main(run: Path, skill: str, stage: str) -> None:
    torch.set_num_threads(1)
    D = EpisodeStore(run / "data", readonly=True)
    model, _ = checkpoint.load(run / "model.safetensors")
    probs, held = [], []
    for e in D.entries:
        if e.skill != skill:
            continue
        z = model.encode(torch.tensor(D.obs(e.index)))
        probs.append(model.success_prob(z, f"{skill}/{stage}").numpy())
        held.append(np.array([stage in frame for frame in D.record(e.index)["info"]["stages"]]))
    p, y = np.concatenate(probs), np.concatenate(held)
    pos, neg = p[y], p[~y]
    _, where, counts = np.unique(np.concatenate([pos, neg]), return_inverse=True, return_counts=True)
    ranks = (np.cumsum(counts) - (counts - 1) / 2)[where]  # 1-based, ties at their mean rank
    auc = (ranks[: len(pos)].sum() - len(pos) * (len(pos) + 1) / 2) / max(len(pos) * len(neg), 1)
    print(f"{run} {skill}/{stage}: {len(p)} frames, the stage truly holds in {len(pos)}; AUC {auc:.3f}")
    for q in (0.5, 0.1, 0.01):
        print(f"  p > {q}: {np.mean(pos > q):.3f} of the true frames, {np.mean(neg > q):.4f} of the others")


if __name__ == "__main__":
    main(Path(sys.argv[1]), sys.argv[2], sys.argv[3])
