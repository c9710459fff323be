"""How well each f_T predicts one skill's trajectories of a run (docs/results.md, "A seventh session").

Run from the repository root::

    python docs/results/dynamics_error.py DATA_RUN SKILL WEIGHTS [WEIGHTS ...]

The last 60 episodes of ``SKILL`` in ``DATA_RUN``'s D are encoded by the first weights' encoder
(all must share it), and every weights' f_T (a grafted skill's own, where it has one) is rolled
5 steps from every fifth frame: the squared error of the predicted latent, summed over its
dimensions, averaged over the windows, one step and five steps ahead.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import torch

from ember_tamp.learning import checkpoint
from ember_tamp.learning.dataset import EpisodeStore
from ember_tamp.learning.models import ActionSpace


def main(run: Path, skill: str, weights: list[Path]) -> None:
    D = EpisodeStore(run / "data", readonly=True)
    episodes = [e.index for e in D.entries if e.skill == skill and e.length >= 5][-60:]
    models = {w: checkpoint.load(w)[0] for w in weights}
    encoder, space = models[weights[0]], ActionSpace()
    data = [
        (encoder.encode(np.asarray(D.obs(i))), space.normalize(torch.as_tensor(D.steps(i)["actions"])))
        for i in episodes
    ]
    with torch.no_grad():
        for w, model in models.items():
            f_T, one, five = model.dynamics(f"{skill}/"), [], []
            for z, a in data:
                for t in range(0, len(a) - 5, 5):
                    err = (f_T.rollout(z[t : t + 1], a[None, t : t + 5])[0] - z[t + 1 : t + 6]).pow(2).sum(-1)
                    one.append(float(err[0]))
                    five.append(float(err[4]))
            steps = f"1 step {np.mean(one):.2f}, 5 steps {np.mean(five):.2f}"
            print(f"{w}: {steps} ({len(one)} windows, {len(data)} episodes)")


if __name__ == "__main__":
    main(Path(sys.argv[1]), sys.argv[2], [Path(w) for w in sys.argv[3:]])
