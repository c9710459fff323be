"""Whether f_T's rollouts rank Eq. 5's candidates as the world would (docs/results.md, "A twenty-seventh session").

Run from the repository root::

    python docs/results/candidate_ranking.py WEIGHTS SKILL [TRIALS [CANDIDATES [EVERY]]]

Runs the learned SKILL (as skills/ has it) from `eval skills`' validation starts (seed 0, its
first row; TRIALS, 3), each trial in a world of its own, for its full 100 steps, never stopped.
At every EVERY-th frame (10) the world is saved and CANDIDATES (32) action sequences of 10 steps
are drawn as the skill's MPC draws them (its gripper_keep, from the robot's command); each is
executed in the simulator from the saved world, and the frames after 1, 2, 3, 5 and 10 of its
steps are encoded. Per horizon L: the value head the fast mode scores with (f_V of the skill's
current stage) at f_T's predicted z_{t+L} against f_V at the z_{t+L} the world gave, across the
candidates from one frame: their correlation, and what the candidate f_T ranks first gets of the
best candidate's gain over the mean (1: the best; 0: no better than a random pick). The world is
restored after each probe, so the trial runs on as it would. The simulator is used to execute
the candidates only: the skill still sees pixels alone.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

import numpy as np
import torch

from ember_tamp.evaluation import run_learned, trial_world
from ember_tamp.learning import checkpoint
from ember_tamp.learning.config import LearnerConfig
from ember_tamp.learning.models import ActionSpace
from ember_tamp.learning.trainer import skill_config
from ember_tamp.skillspec import load_skills

HORIZONS = (1, 2, 3, 5, 10)


def probe(model: Any, scene: Any, policy: Any, keep: float, n: int, gen: torch.Generator) -> dict[int, np.ndarray]:
    """From the world as it is: per horizon, (predicted, true) f_V of n candidates, shape (2, n)."""
    space, stage = ActionSpace(), policy.stage
    v = model.V(stage)
    with torch.no_grad():
        z = model.encode(scene.render()[None], policy.skill)
        seqs = space.sample_sequences(n, max(HORIZONS), keep, scene.gripper, gen)
        rolled = model.dynamics(stage).rollout(z.expand(n, -1), space.normalize(seqs))
        snap = scene.snapshot()
        seen: dict[int, list[np.ndarray]] = {L: [] for L in HORIZONS}
        for seq in seqs.numpy():
            scene.restore(snap)
            for step, a in enumerate(seq, start=1):
                scene.step(a)
                if step in seen:
                    seen[step].append(scene.render())
        scene.restore(snap)
        scene.forget(snap)
        out = {}
        for L in HORIZONS:
            true = v(model.encode(np.stack(seen[L]), policy.skill))
            out[L] = np.stack([v(rolled[:, L - 1]).numpy(), true.numpy()])
    return out


def main(weights: Path, skill: str, trials: int, n: int, every: int) -> None:
    torch.set_num_threads(1)
    model = checkpoint.load(weights)[0]
    spec = load_skills()[skill]
    keep = skill_config(spec, LearnerConfig()).mpc.gripper_keep
    gen = torch.Generator().manual_seed(0)
    found: dict[int, list[np.ndarray]] = {L: [] for L in HORIZONS}
    for i in range(trials):
        with trial_world(spec.rows[0], i, "val", 0, tuple(model.cfg.cameras)) as (scene, _start, trial):

            def look(t: int, policy: Any) -> None:
                if t % every == 0 and t < model.cfg.H_test:
                    for L, pair in probe(model, scene, policy, keep, n, gen).items():
                        found[L].append(pair)

            run_learned(scene, model, spec, "ember", model.cfg.H_test, trial, None, False, look)
    print(f"{skill}: {len(found[1])} frames of {trials} validation trials, {n} candidates each, {weights}")
    for L in HORIZONS:
        corr, share = [], []
        for hat, true in found[L]:
            if hat.std() > 0 and true.std() > 0:
                corr.append(np.corrcoef(hat, true)[0, 1])
            gain = true.max() - true.mean()
            if gain > 1e-6:
                share.append((true[hat.argmax()] - true.mean()) / gain)
        print(
            f"L={L:2d}: correlation across candidates {np.mean(corr):.2f}; the pick gets {np.mean(share):.2f} of the "
            f"best gain; true spread {np.mean([t.std() for _, t in found[L]]):.4f}"
        )


if __name__ == "__main__":
    a = sys.argv[1:]
    main(
        Path(a[0]),
        a[1],
        int(a[2]) if len(a) > 2 else 3,
        int(a[3]) if len(a) > 3 else 32,
        int(a[4]) if len(a) > 4 else 10,
    )
