"""How far ahead f_T's rollouts stay worth scoring (docs/results.md, "A twenty-seventh session").

Run from the repository root::

    python docs/results/horizon_error.py DATA_RUN SKILL WEIGHTS [EPISODES]

The last EPISODES (60) episodes of ``SKILL`` in ``DATA_RUN``'s D (the robot's own trajectories)
are encoded by WEIGHTS' encoder, and from every other frame its f_T is rolled L = 1, 2, 3, 5 and
10 steps through the actions the robot took. Per L: the squared error of the predicted latent
(summed over its dimensions), and, per stage of the skill, the value head the fast mode scores
with (f_V) at the predicted z_{t+L} against f_V at the z_{t+L} actually encoded: the mean
absolute error; the spread (standard deviation) of the true change f_V(z_{t+L}) - f_V(z_t) over
the windows, which is what the actions do to the value; and the correlation of the predicted
change with the true one (1: the rollout ranks what the actions did as the real frames do; Eq. 5
ranks candidate sequences from one z_t by that predicted value).
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import torch

from ember_tamp.learning import checkpoint
from ember_tamp.learning.dataset import EpisodeStore
from ember_tamp.learning.models import ActionSpace

HORIZONS = (1, 2, 3, 5, 10)


def main(run: Path, skill: str, weights: Path, count: int) -> None:
    torch.set_num_threads(1)
    model = checkpoint.load(weights)[0]
    D = EpisodeStore(run / "data", readonly=True)
    episodes = [e.index for e in D.entries if e.skill == skill and e.length > max(HORIZONS)][-count:]
    space = ActionSpace()
    stages = [s for s in model.stages if s.startswith(f"{skill}/")]
    f_T = model.dynamics(f"{skill}/")
    err: dict[int, list[float]] = {L: [] for L in HORIZONS}
    v_hat: dict[tuple[int, str], list[float]] = {(L, s): [] for L in HORIZONS for s in stages}
    v_true: dict[tuple[int, str], list[float]] = {(L, s): [] for L in HORIZONS for s in stages}
    v_now: dict[str, list[float]] = {s: [] for s in stages}
    with torch.no_grad():
        for i in episodes:
            z = model.encode(np.asarray(D.obs(i)), skill)
            a = space.normalize(torch.as_tensor(D.steps(i)["actions"]))
            for t in range(0, len(a) - max(HORIZONS), 2):
                rolled = f_T.rollout(z[t : t + 1], a[None, t : t + max(HORIZONS)])[0]
                for s in stages:
                    v_now[s].append(float(model.V(s)(z[t : t + 1])[0]))
                for L in HORIZONS:
                    err[L].append(float((rolled[L - 1] - z[t + L]).pow(2).sum()))
                    for s in stages:
                        v = model.V(s)
                        v_hat[L, s].append(float(v(rolled[L - 1 : L])[0]))
                        v_true[L, s].append(float(v(z[t + L : t + L + 1])[0]))
    print(f"{skill}: {len(err[1])} windows from {len(episodes)} episodes of {run}, {weights}")
    for L in HORIZONS:
        parts = [f"L={L:2d}: latent error {np.mean(err[L]):6.2f}"]
        for s in stages:
            hat, true, now = np.array(v_hat[L, s]), np.array(v_true[L, s]), np.array(v_now[s])
            corr = float(np.corrcoef(hat - now, true - now)[0, 1])
            parts.append(
                f"{s.split('/')[1]}: |error| {np.abs(hat - true).mean():.3f}, true change "
                f"{(true - now).std():.3f}, corr {corr:.2f}"
            )
        print("; ".join(parts))


if __name__ == "__main__":
    a = sys.argv[1:]
    main(Path(a[0]), a[1], Path(a[2]), int(a[3]) if len(a) > 3 else 60)
