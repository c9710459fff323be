"""What an insert-marker run's last-stage value head says after the marker was let go (the fifty-second session).

Reads the skill's own trajectories in RUN's D (after its random-action ones) and, at every frame,
the gripper command last executed (the memory the value head reads) and D's stored truth (for
this report only; the learner never opens it): whether the marker is still in the hand and
whether it stands in the holder. Groups the frames

- held: the command last executed shut, the marker in the hand;
- let go, inserted: the marker standing in the holder;
- let go, not inserted: the marker out of the hand and not in the holder;

and prints the last stage's value head V (with the memory) and classifier in each, and how well
V tells "inserted" from "let go, not inserted" (AUC). If V reads the two alike, opening anywhere
looks to Eq. 5 as good as opening over the cup. Run from the repository root:
    python docs/results/fifty-second-session/release_values.py runs/s56/IT0 [runs/s56/IL0 ...]
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import torch

from ember_tamp.learning import checkpoint
from ember_tamp.learning.dataset import EpisodeStore

SKILL = "insert-marker"


def auc(pos: np.ndarray, neg: np.ndarray) -> float:
    """P(a positive's score > a negative's), ties half."""
    if len(pos) == 0 or len(neg) == 0:
        return float("nan")
    allv = np.concatenate([pos, neg])
    ranks = allv.argsort().argsort().astype(float)
    # average ranks of ties
    for v in np.unique(allv):
        m = allv == v
        ranks[m] = ranks[m].mean()
    return float((ranks[: len(pos)].sum() - len(pos) * (len(pos) - 1) / 2) / (len(pos) * len(neg)))


def main(run: Path) -> None:
    torch.set_num_threads(1)
    model, meta = checkpoint.load(run / "model.safetensors")
    D = EpisodeStore(run / "data", readonly=True)
    random_ones = meta.get("config", {}).get("pretrain_trajectories", 0)
    own = [e.index for e in D.entries if e.skill == SKILL][random_ones:]
    last = model.stages_of(SKILL)[-1]
    groups: dict[str, list[np.ndarray]] = {"held": [], "let go, inserted": [], "let go, not inserted": []}
    probs: dict[str, list[np.ndarray]] = {k: [] for k in groups}
    dropped_shut = 0  # frames with the marker out of the hand, not inserted, and the memory shut
    for i in own:
        rec = D.record(i)
        obs = np.array(D.obs(i))
        acts = np.load(run / "data" / f"{i:06d}" / "steps.npz")["actions"]
        grip0 = float(rec["info"].get("grip", 1.0))
        memory = np.concatenate([[grip0], acts[:, 4]])  # the command last executed before each frame
        held = np.array(
            [any(a.startswith("(in marker") and a.endswith(" robot)") for a in atoms) for atoms in rec["truth"]]
        )
        stages = rec["info"]["stages"]
        inserted = np.array(["inserted" in s for s in stages])
        with torch.no_grad():
            z = model.encode(obs, SKILL)
            v = model.V(last)(model.with_memory(z, last, torch.as_tensor(memory, dtype=z.dtype))).numpy().ravel()
            p = model.success_prob(z, last).numpy().ravel()
        masks = {
            "held": held & (memory > 0.5),
            "let go, inserted": inserted,
            "let go, not inserted": ~held & ~inserted,
        }
        dropped_shut += int((masks["let go, not inserted"] & (memory > 0.5)).sum())
        for k, m in masks.items():
            groups[k].append(v[m])
            probs[k].append(p[m])
    print(f"{run} ({len(own)} trajectories), stage {last}:")
    for k in groups:
        v, p = np.concatenate(groups[k]), np.concatenate(probs[k])
        if len(v) == 0:
            print(f"  {k}: 0 frames")
            continue
        print(
            f"  {k}: {len(v)} frames; V {np.median(v):.3f} median "
            f"({np.percentile(v, 10):.3f}-{np.percentile(v, 90):.3f}, 10th-90th), mean {v.mean():.3f}; "
            f"classifier p > 0.5 on {np.mean(p > 0.5):.3f}"
        )
    ins, drop = np.concatenate(groups["let go, inserted"]), np.concatenate(groups["let go, not inserted"])
    held_v = np.concatenate(groups["held"])
    print(f"  let go and not inserted with the memory shut (closed again): {dropped_shut} of {len(drop)} frames")
    print(f"  AUC of V, inserted against let go and not inserted: {auc(ins, drop):.3f}")
    print(f"  AUC of V, held against let go and not inserted: {auc(held_v, drop):.3f}")


if __name__ == "__main__":
    for r in sys.argv[1:]:
        main(Path(r))
