"""Whether the frozen latent keeps a place skill's item in the fingers: a supervised probe.

See docs/results.md, "A fifteenth session". Run from the repository root::

    python docs/results/place_probe.py WEIGHTS RUN SKILL [pixels]

Every frame of SKILL's own trajectories in RUN's D is labelled by the simulator's truth
recorded beside D: the item held, and (among the frames with empty fingers) the item resting
where the skill puts it. One fresh head per label (the shipped classifier architecture,
balanced BCE, 800 steps; ``probe_latent.probe``) is fitted to the *true labels* of three
quarters of the episodes on WEIGHTS' latent, and tested on the rest; with ``pixels``, also a
CNN on the four cameras' pixels (``probe_latent.probe_pixels``). The labels are privileged,
so this is a diagnosis, never training: its F1 is a ceiling for any classifier on that latent
for these frames, whatever its examples. Where place_reward.py finds the skill's own heads
reading a held item and one let go alike, this says whether the latent could have told them
apart.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import torch

sys.path.insert(0, str(Path(__file__).parent))
from place_reward import truth_labels
from probe_latent import encode, probe, probe_pixels

from ember_tamp.learning import checkpoint
from ember_tamp.learning.dataset import EpisodeStore
from ember_tamp.skillspec import load_skills


def main(weights: Path, run: Path, skill: str, pixels: bool) -> dict[str, dict[str, object]]:
    torch.manual_seed(0)
    torch.set_num_threads(1)
    model, _ = checkpoint.load(weights)
    spec = load_skills(Path("skills"))[skill]
    D = EpisodeStore(run / "data", readonly=True)
    obs, held, placed, episode = [], [], [], []
    for e in (e for e in D.entries if e.skill == skill):
        h, p = truth_labels(spec, D.record(e.index)["truth"])
        obs.append(np.array(D.obs(e.index)))
        held.append(h)
        placed.append(p)
        episode += [e.index] * len(h)
    frames = np.concatenate(obs)
    z = encode(model, frames)
    is_held, is_placed = torch.from_numpy(np.concatenate(held)), torch.from_numpy(np.concatenate(placed))
    held_out = torch.from_numpy(np.array(episode) % 4 == 3)
    out: dict[str, dict[str, object]] = {}
    for name, holds, judged in (
        ("item held (all frames)", is_held, torch.ones(len(z), dtype=torch.bool)),
        ("item placed (frames with empty fingers)", is_placed, ~is_held),
    ):
        train = torch.nonzero(judged & ~held_out).squeeze(1)
        test = torch.nonzero(judged & held_out).squeeze(1)
        row: dict[str, object] = {"positives": int(holds[judged].sum()), "judged": int(judged.sum())}
        row["latent"] = probe(z, model.cfg, holds, train, test)
        if pixels:
            row["pixels"] = probe_pixels(frames, holds, train, test)
        out[name] = row
    return out


if __name__ == "__main__":
    a = sys.argv[1:]
    print(json.dumps(main(Path(a[0]), Path(a[1]), a[2], "pixels" in a[3:]), indent=1))
