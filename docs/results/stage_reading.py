"""Does a skill's stage classifier read its stage on an attempt's frames? (docs/results.md, "An eighteenth session").

Run from the repository root::

    python docs/results/stage_reading.py ROW TRIALS WEIGHTS [WEIGHTS ...]

From TRIALS of the row's seeded validation starts the oracle (privileged: a way to put the arm
where the stages hold, never a skill's data) runs the row's action for up to 60 steps, three in
ten followed by one uniformly random step, so that the frames are not only the oracle's path. Each
frame is labelled by each stage's own `when` conditions (`sim.stages`, the simulator's truth,
read for this report only). Every weights file's stage classifiers read the same frames; per
stage: the frames where it holds and where it does not, the classifier's mean probability on
each, its ROC AUC, and its recall and false-positive rate at the 0.5 threshold the policy uses.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import torch

from ember_tamp.evaluation import start_action
from ember_tamp.learning import checkpoint
from ember_tamp.learning.models import ActionSpace
from ember_tamp.skillspec import load_skills
from sim import oracle, samplers, stages
from sim.scene import DeskScene


def auc(p: np.ndarray, y: np.ndarray) -> float:
    """The probability that a frame where the stage holds scores above one where it does not."""
    pos, neg = p[y], p[~y]
    if not len(pos) or not len(neg):
        return float("nan")
    order = np.argsort(np.concatenate([pos, neg]), kind="stable")
    ranks = np.empty(len(order))
    ranks[order] = np.arange(1, len(order) + 1)
    return float((ranks[: len(pos)].sum() - len(pos) * (len(pos) + 1) / 2) / (len(pos) * len(neg)))


def main(row: str, trials: int, paths: list[Path]) -> None:
    torch.set_num_threads(1)
    spec = load_skills()[start_action(row)]
    models = [checkpoint.load(p)[0] for p in paths]
    space, rng = ActionSpace(), torch.Generator().manual_seed(0)
    index = samplers.SKILL_ROWS.index(row)
    frames, labels = [], []
    for i in range(trials):
        with DeskScene(cameras=tuple(models[0].cfg.cameras)) as scene:
            start = samplers.sample_skill(scene, row, np.random.default_rng([0, index, i]), "val")
            assert start.action is not None
            controller = oracle.ORACLES[start.action](scene, start.targets)
            for k, action in enumerate(controller):
                if k >= 60:
                    break
                detour = float(torch.rand(1, generator=rng)) < 0.3
                for a in [action] + ([space.sample(1, rng)[0].numpy()] if detour else []):
                    scene.step(a)
                    frames.append(scene.render())
                    labels.append([stages.stage_holds(scene, tuple(s.when)) for s in spec.stages])
    obs, y = np.asarray(frames), np.asarray(labels)
    print(f"{row}: {len(obs)} frames of {trials} oracle attempts with random steps between")
    for path, model in zip(paths, models, strict=True):
        with torch.no_grad():
            z = torch.cat([model.encode(obs[j : j + 256]) for j in range(0, len(obs), 256)])
        for s, stage in enumerate(spec.stages):
            key = f"{spec.name}/{stage.name}"
            if key not in model.stages:
                continue
            with torch.no_grad():
                p = model.success_prob(z, key).numpy()
            holds = y[:, s]
            on = p[holds] if holds.any() else np.full(1, np.nan)
            print(
                f"  {path}: {stage.name}: holds in {int(holds.sum())}, not in {int((~holds).sum())}; mean p "
                f"{on.mean():.3f} / {p[~holds].mean():.3f}; AUC {auc(p, holds):.3f}; "
                f"recall at 0.5 {np.mean(on > 0.5):.3f}, false positives {np.mean(p[~holds] > 0.5):.3f}",
                flush=True,
            )


if __name__ == "__main__":
    a = sys.argv[1:]
    main(a[0], int(a[1]), [Path(p) for p in a[2:]])
