"""Whether the shared latent z says the gripper is shut (the truth's `(grasped robot)`).

A probe of the shipped encoder on a run's own trajectories of a skill: a classifier (linear, and
an MLP) fitted on every other trajectory's frames reads the truth's gripper state from z, and is
scored on the rest (balanced accuracy). Beside it, how often the robot's own last gripper command
agrees with that truth. Run from the repository root (the thirty-sixth session's protocol,
addendum 1):

    python docs/results/thirty-sixth-session/gripper_probe.py runs/s34/PCN0 place-in-cabinet 120
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import torch

from ember_tamp.learning import checkpoint
from ember_tamp.learning.dataset import EpisodeStore


def frames(run: Path, skill: str, n: int) -> tuple[np.ndarray, ...]:
    """z, the truth's gripper state, the command executed before each frame, and the episode of each."""
    model, _ = checkpoint.load(Path("weights/ember.safetensors"))
    store = EpisodeStore(run / "data", readonly=True)
    episodes = [e.index for e in store.entries if e.skill == skill][-n:]
    zs, shut, command, which = [], [], [], []
    for i in episodes:
        zs.append(model.encode(np.array(store.obs(i))).numpy())
        shut.append(np.array(["(grasped robot)" in atoms for atoms in store.record(i)["truth"]], float))
        command.append(np.concatenate([[np.nan], store.steps(i)["actions"][:, 4]]))
        which.append(np.full(len(shut[-1]), i))
    return (*(np.concatenate(x) for x in (zs, shut, command, which)), np.array(episodes))


def balanced(predicted: np.ndarray, truth: np.ndarray) -> tuple[float, float, float]:
    shut_recall, open_recall = predicted[truth].mean(), (~predicted[~truth]).mean()
    return 0.5 * (shut_recall + open_recall), shut_recall, open_recall


def main(run: Path, skill: str, n: int) -> None:
    torch.set_num_threads(1)
    z, shut, command, which, episodes = frames(run, skill, n)
    known = ~np.isnan(command)
    agree = ((command[known] > 0.5) == (shut[known] > 0.5)).mean()
    print(f"{len(episodes)} trajectories, {len(shut)} frames; shut in {shut.mean():.3f}; "
          f"the last command agrees with the truth on {agree:.3f}")  # fmt: skip
    train = np.isin(which, episodes[::2])
    x = torch.tensor((z - z[train].mean(0)) / (z[train].std(0) + 1e-6), dtype=torch.float32)
    y = torch.tensor(shut, dtype=torch.float32)
    weight = torch.tensor(np.where(shut[train] > 0.5, 0.5 / shut[train].mean(), 0.5 / (1 - shut[train].mean())))
    for name, hidden in (("linear", 0), ("mlp", 128)):
        torch.manual_seed(0)
        net: torch.nn.Module = (
            torch.nn.Linear(x.shape[1], 1)
            if not hidden
            else torch.nn.Sequential(torch.nn.Linear(x.shape[1], hidden), torch.nn.ReLU(), torch.nn.Linear(hidden, 1))
        )
        opt = torch.optim.Adam(net.parameters(), 1e-3 if hidden else 1e-2, weight_decay=1e-4)
        for _ in range(1500):
            opt.zero_grad()
            logits = net(x[train])[:, 0]
            loss = torch.nn.functional.binary_cross_entropy_with_logits(logits, y[train], reduction="none")
            (loss * weight.float()).mean().backward()
            opt.step()
        with torch.no_grad():
            predicted = net(x[~train])[:, 0].numpy() > 0
        truth = shut[~train] > 0.5
        acc, s, o = balanced(predicted, truth)
        print(f"{name}: held-out trajectories, balanced accuracy {acc:.3f} (shut recall {s:.3f}, open recall "
              f"{o:.3f}; {truth.sum()} shut, {(~truth).sum()} open frames)")  # fmt: skip


if __name__ == "__main__":
    main(Path(sys.argv[1]), sys.argv[2], int(sys.argv[3]))
