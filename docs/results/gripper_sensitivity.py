"""How much Eq. 5's score depends on the first action's gripper command (docs/results.md, "A ninth session").

Run from the repository root::

    python docs/results/gripper_sensitivity.py WEIGHTS RUN SKILL STAGE [FRAMES]

On up to FRAMES (200) frames of SKILL's own trajectories in RUN's D in which an item is held
(the simulator's truth recorded beside D, used only to choose the frames), m0 = 150 candidate
sequences are sampled as Eq. 5 samples them and scored as the weights' MPC scores them (the
value head in the fast mode, else the max over m1 of Q at z_{t+L}), twice: with every
sequence's first gripper command set to close, and set to open. It reports the mean absolute
change of a sequence's score between the two, beside the spread (standard deviation) of the
scores across the candidates, and the share of frames in which the best sequence closes the
gripper. For comparison, the same for the stage's Q-function read at z_t itself (as
``ember-no-dynamics`` reads it): the mean of Q(z_t, a) with a's gripper closed minus opened,
over m1 sampled actions, beside the spread of those Q values. Where the stage's Q and V read the
gripper memory (``grip_memory``), z_t carries the command D recorded one step before the frame
(unknown, halfway, on a trajectory's first frame) and a candidate's z_{t+L} its last step's, as
Eq. 5 reads them (``mpc._score``).
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import torch

from ember_tamp.learning import checkpoint
from ember_tamp.learning.dataset import EpisodeStore
from ember_tamp.learning.models import ActionSpace, append_memory


@torch.no_grad()
def main(weights: Path, run: Path, skill: str, stage: str, frames: int) -> dict[str, object]:
    model, _ = checkpoint.load(weights)
    mpc, space, key = model.cfg.mpc, ActionSpace(), f"{skill}/{stage}"
    gen = torch.Generator().manual_seed(0)
    D = EpisodeStore(run / "data", readonly=True)
    z_held, grip_held = [], []
    for e in D.entries:
        if e.skill == skill:
            held = np.array(["(grasped robot)" in atoms for atoms in D.record(e.index)["truth"]])
            if held.any():
                z_held.append(model.encode(np.array(D.obs(e.index))[held]))
                before = np.concatenate([[np.nan], D.steps(e.index)["actions"][:, 4]])  # the command before each frame
                grip_held.append(torch.as_tensor(before[: len(held)][held], dtype=torch.float32))
    z_all, grip_all = torch.cat(z_held)[:frames], torch.cat(grip_held)[:frames]

    def score(z: torch.Tensor, seqs: torch.Tensor) -> torch.Tensor:
        actions = space.normalize(seqs)
        z_L = model.dynamics(key).rollout(z.expand(len(seqs), -1), actions)[:, -1]
        if model.reads_memory(key):  # z_{t+L} carries the sequence's last command, as Eq. 5 reads it
            z_L = append_memory(z_L, actions[:, -1, 4])
        if mpc.fast:
            return model.V(key)(z_L)
        a = space.normalize(space.sample(len(seqs) * mpc.m1, gen)).view(len(seqs), mpc.m1, 5)
        return model.Q(key)(z_L.unsqueeze(1).expand(-1, mpc.m1, -1), a).amax(dim=1)

    change, spread, closes, q_change, q_spread = [], [], 0, [], []
    for z, grip in zip(z_all, grip_all, strict=True):
        a = space.sample(mpc.m1, gen)
        shut_a, open_a = a.clone(), a.clone()
        shut_a[:, 4], open_a[:, 4] = 1.0, 0.0
        z_t = model.with_memory(z[None], key, None if torch.isnan(grip) else float(grip))
        q_shut = model.Q(key)(z_t.expand(len(a), -1), space.normalize(shut_a))
        q_open = model.Q(key)(z_t.expand(len(a), -1), space.normalize(open_a))
        q_change.append(float((q_shut - q_open).mean()))
        q_spread.append(float(torch.cat([q_shut, q_open]).std()))
        seqs = space.sample(mpc.m0 * mpc.L, gen).view(mpc.m0, mpc.L, 5)
        shut, opened = seqs.clone(), seqs.clone()
        shut[:, 0, 4], opened[:, 0, 4] = 1.0, 0.0
        s_shut, s_open = score(z[None], shut), score(z[None], opened)
        change.append(float((s_shut - s_open).abs().mean()))
        spread.append(float(torch.cat([s_shut, s_open]).std()))
        closes += bool(s_shut.max() > s_open.max())
    return {"frames": len(z_all), "fast": mpc.fast,
            "mean |score(close) - score(open)|": round(float(np.mean(change)), 4),
            "score spread across candidates": round(float(np.mean(spread)), 4),
            "best sequence closes": round(closes / max(len(z_all), 1), 3),
            "Q at z_t: mean Q(close) - Q(open)": round(float(np.mean(q_change)), 4),
            "Q at z_t: spread across m1 actions": round(float(np.mean(q_spread)), 4)}  # fmt: skip


if __name__ == "__main__":
    a = sys.argv[1:]
    print(json.dumps(main(Path(a[0]), Path(a[1]), a[2], a[3], int(a[4]) if len(a) > 4 else 200)))
