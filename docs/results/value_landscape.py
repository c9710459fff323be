"""Whether a skill's value head rises as the robot nears its stage (docs/results.md, session 27).

Run from the repository root::

    python docs/results/value_landscape.py WEIGHTS RUN SKILL [EVERY]

On every EVERY-th (default 3) of the skill's own trajectories in RUN's D (after its
random-action ones), encoded by WEIGHTS' shared model, and per stage of the skill: how often
WEIGHTS' classifier fires (p > 0.5: Eq. 4's reward there) on the frames where the stage truly
held and on the others (D's privileged record, for this report only), and the mean and spread
of WEIGHTS' value head (the fast MPC's score of a predicted latent) on frames grouped by how
many steps later the stage first truly held (0: it holds; "never": not again in that
trajectory). A value head that guides MPC rises towards 0 steps.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import torch

from ember_tamp.learning import checkpoint
from ember_tamp.learning.dataset import EpisodeStore

NEVER = 10**6
BANDS = ((0, 0), (1, 5), (6, 20), (21, 60), (61, NEVER - 1), (NEVER, NEVER))


def steps_to_hold(held: np.ndarray) -> np.ndarray:
    """Per frame, the steps until the stage next holds (0 where it holds; NEVER if it does not again)."""
    out = np.full(len(held), NEVER)
    nxt = NEVER
    for t in range(len(held) - 1, -1, -1):
        nxt = 0 if held[t] else (nxt + 1 if nxt < NEVER else NEVER)
        out[t] = nxt
    return out


def own_episodes(run: Path, skill: str, every: int) -> tuple[EpisodeStore, list[int]]:
    """RUN's D, read-only, and every ``every``-th of the skill's own trajectories after its random-action ones."""
    _, meta = checkpoint.load(run / "model.safetensors")
    D = EpisodeStore(run / "data", readonly=True)
    random_ones = meta.get("config", {}).get("pretrain_trajectories", 0)
    return D, [e.index for e in D.entries if e.skill == skill][random_ones:][::every]


def main(weights: Path, run: Path, skill: str, every: int) -> None:
    torch.set_num_threads(1)
    model, _ = checkpoint.load(weights)
    D, own = own_episodes(run, skill, every)
    print(f"{weights} on {run}: {len(own)} {skill} trajectories")
    latents, reached = {}, {}
    for i in own:
        with torch.no_grad():
            latents[i] = model.encode(np.array(D.obs(i)), skill)
        reached[i] = D.record(i)["info"]["stages"]
    for stage in model.stages_of(skill):
        name = stage.split("/", 1)[1]
        values, probs, held, later = [], [], [], []
        for i in own:
            h = np.array([name in frame for frame in reached[i]])
            with torch.no_grad():
                values.append(model.V(stage)(latents[i]).numpy())
                probs.append(model.success_prob(latents[i], stage).numpy())
            held.append(h)
            later.append(steps_to_hold(h))
        v, p, h, d = map(np.concatenate, (values, probs, held, later))
        on = f"{np.mean(p[h] > 0.5):.3f}" if h.any() else "-"
        print(f"  {stage}: {len(v)} frames, {h.sum()} where it holds; the classifier fires on {on} of those")
        print(f"    and on {np.mean(p[~h] > 0.5):.4f} of the others")
        for lo, hi in BANDS:
            band = (d >= lo) & (d <= hi)
            if band.any():
                label = "never" if lo == NEVER else f"{lo}" if lo == hi else f"{lo}-{hi if hi < NEVER - 1 else 'more'}"
                mean, spread = v[band].mean(), v[band].std()
                print(f"    steps until it holds {label}: {band.sum()} frames, value {mean:.3f} ± {spread:.3f}")


if __name__ == "__main__":
    a = sys.argv[1:]
    main(Path(a[0]), Path(a[1]), a[2], int(a[3]) if len(a) > 3 else 3)
