"""How far below the maximum over many actions Eq. 4's maximum over a few lies (docs/results.md, session 27).

Run from the repository root::

    python docs/results/qmax_gap.py WEIGHTS RUN SKILL [EVERY]

On every EVERY-th (default 4) of the skill's own trajectories in RUN's D (after its random-action
ones), encoded by WEIGHTS' shared model, and for each of the skill's stages' Q-functions in
WEIGHTS: the mean over frames of max_a Q(z, a) over 8, 64 and 512 actions drawn uniformly from
the action box (as Eq. 4's targets draw them, `q_actions`), and the spread of the 512-action
maximum over frames, to set the gaps beside. Also the mean over frames of Q at the action the
robot took there.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import torch

from ember_tamp.learning import checkpoint
from ember_tamp.learning.models import ActionSpace

sys.path.insert(0, str(Path(__file__).parent))
from value_landscape import own_episodes

COUNTS = (8, 64, 512)


@torch.no_grad()
def best_of(q: torch.nn.Module, z: torch.Tensor, space: ActionSpace, n: int, g: torch.Generator) -> torch.Tensor:
    out = []
    for j in range(0, len(z), 64):
        zj = z[j : j + 64]
        a = space.normalize(space.sample(len(zj) * n, g)).view(len(zj), n, 5)
        out.append(q(zj.unsqueeze(1).expand(-1, n, -1), a).amax(dim=1))
    return torch.cat(out)


def main(weights: Path, run: Path, skill: str, every: int) -> None:
    torch.set_num_threads(1)
    model, _ = checkpoint.load(weights)
    D, own = own_episodes(run, skill, every)
    obs = np.concatenate([np.array(D.obs(i)[:-1]) for i in own])
    acts = np.concatenate([D.steps(i)["actions"] for i in own])
    space, g = ActionSpace(), torch.Generator().manual_seed(0)
    with torch.no_grad():
        z = torch.cat([model.encode(obs[j : j + 256], skill) for j in range(0, len(obs), 256)])
    print(f"{weights} on {run}: {len(own)} {skill} trajectories, {len(z)} frames")
    for stage in model.stages_of(skill):
        q = model.Q(stage)
        with torch.no_grad():
            taken = q(z, space.normalize(torch.as_tensor(acts, dtype=torch.float32)))
        maxima = {n: best_of(q, z, space, n, g) for n in COUNTS}
        cells = "  ".join(f"max of {n}: {float(m.mean()):.3f}" for n, m in maxima.items())
        spread = float(maxima[512].std())
        print(f"  {stage}: Q at the action taken {float(taken.mean()):.3f}; {cells}; spread over frames {spread:.3f}")


if __name__ == "__main__":
    a = sys.argv[1:]
    main(Path(a[0]), Path(a[1]), a[2], int(a[3]) if len(a) > 3 else 4)
