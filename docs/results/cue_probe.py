"""What the colour cue says of where an item is (docs/results.md, "An eighteenth session").

Run from the repository root, on frames `item_probe.py` saved::

    python docs/results/cue_probe.py FRAMES.npz [OTHER.npz]

`models.ColourCue` (`cue: rare-colour`) is fitted on the pixels of the first three quarters of
FRAMES, then the item's x, y (and, with the hand within 10 cm, the item's offset from the hand)
are read back from the cue as `item_probe.py` reads them from z: ridge regression and an MLP
fitted on those frames, read on the last quarter; mean horizontal error in cm beside guessing
the mean. With OTHER (frames of other objects, e.g. `item_probe.py ... test`), the same probes,
fitted on FRAMES' three quarters, are read on all of OTHER. The labels are the simulator's
truth: a measurement, never the cue's input.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import torch
from item_probe import mean_error, mlp_error, ridge_error

from ember_tamp.learning.models import ColourCue, to_input

LAMBDAS = (0.1, 1.0, 10.0, 100.0)


def read(cue: ColourCue, obs: np.ndarray) -> np.ndarray:
    with torch.no_grad():
        return torch.cat([cue(to_input(obs[j : j + 200])) for j in range(0, len(obs), 200)]).numpy()


def main(frames: Path, other: Path | None) -> None:
    torch.set_num_threads(1)
    d = np.load(frames)
    n = len(d["item"])
    cut = n * 3 // 4
    cue = ColourCue(d["obs"].shape[1], d["obs"].shape[2])
    cue.fit(d["obs"][:cut])
    f = read(cue, d["obs"])
    item = d["item"]
    print(
        f"{frames}: {n} frames, {n - cut} held out; the item: the mean {mean_error(item, cut):.1f} cm, "
        f"ridge on the cue {ridge_error(f, item, cut, LAMBDAS):.1f}, MLP {mlp_error(f, item, cut):.1f}"
    )
    offset = item - d["ee"]
    near = np.flatnonzero(np.linalg.norm(offset, axis=1) < 0.10)
    rows = np.concatenate([near[near < cut], near[near >= cut]])
    k = int((near < cut).sum())
    print(
        f"item - hand offset, hand within 10 cm ({k} training, {len(rows) - k} held out): the mean "
        f"{mean_error(offset[rows], k):.1f}, ridge {ridge_error(f[rows], offset[rows], k, LAMBDAS):.1f}, "
        f"MLP {mlp_error(f[rows], offset[rows], k):.1f}"
    )
    if other is not None:
        o = np.load(other)
        x, y = np.concatenate([f[:cut], read(cue, o["obs"])]), np.concatenate([item[:cut], o["item"]])
        print(
            f"{other} ({len(o['item'])} frames, probes fitted on {frames}): the mean {mean_error(y, cut):.1f}, "
            f"ridge {ridge_error(x, y, cut, LAMBDAS):.1f}, MLP {mlp_error(x, y, cut):.1f}"
        )


if __name__ == "__main__":
    a = sys.argv[1:]
    main(Path(a[0]), Path(a[1]) if len(a) > 1 else None)
