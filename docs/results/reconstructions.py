"""What a VAE keeps of a frame: frames of D beside their reconstructions (docs/results.md).

Run from the repository root::

    python docs/results/reconstructions.py RUN OUT.png WEIGHTS [WEIGHTS ...]

Frame 10 of the first trajectory of two object skills in RUN's D (grasp-from-desk, an object on
the desk; place-in-left-drawer, an object in the gripper), the four cameras side by side, each
followed by its reconstruction through each weights file's encoder mean and decoder.
"""

from __future__ import annotations

import sys
from pathlib import Path

import imageio.v3 as iio
import numpy as np
import torch

from ember_tamp.learning import checkpoint
from ember_tamp.learning.dataset import EpisodeStore
from ember_tamp.learning.models import to_input

SKILLS = ("grasp-from-desk", "place-in-left-drawer")
FRAME = 10


def main(run: Path, out: Path, weights: list[Path]) -> None:
    store = EpisodeStore(run / "data", readonly=True)
    models = [checkpoint.load(w)[0] for w in weights]
    rows = []
    for skill in SKILLS:
        index = next(e.index for e in store.entries if e.skill == skill)
        obs = np.array(store.obs(index))[FRAME : FRAME + 1]
        rows.append(np.concatenate(list(obs[0]), axis=1))
        for model in models:
            with torch.no_grad():
                recon = model.f_dec(model.f_enc(to_input(obs))[0])[0].clamp(0, 1)
            n = len(model.cfg.cameras)
            images = (recon * 255).byte().reshape(n, 3, *recon.shape[1:]).permute(0, 2, 3, 1).numpy()
            rows.append(np.concatenate(list(images), axis=1))
    iio.imwrite(out, np.concatenate(rows, axis=0))
    print(f"{out}: per skill, the frame, then {', '.join(str(w) for w in weights)}")


if __name__ == "__main__":
    main(Path(sys.argv[1]), Path(sys.argv[2]), [Path(a) for a in sys.argv[3:]])
