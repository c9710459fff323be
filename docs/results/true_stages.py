"""Whether Algorithm 1 learns a staged skill when every stage's reward is right (results.md, session 19).

Run from the repository root, on a frozen-latent run that has finished its pretraining::

    python docs/results/true_stages.py SOURCE_RUN OUT_RUN SKILL CONFIG [SKILLS_DIR] [--set NAME=VALUE]

``true_reward.py`` (the fourth training's diagnosis) rewards a skill's final stage alone by the
truth; this one keeps every stage. (The learner option ``reward: truth``, of the twenty-sixth
session, does the same inside ``ember-tamp train``, but tells the policy its stages from the
truth directly instead of fitting the classifiers to it.) It runs the per-skill phase exactly as ``ember-tamp train
--pretrained-from SOURCE_RUN --config CONFIG`` does, with one change, a privileged one: each
stage's classifier is fitted to, and Eq. 4's target rewarded by, whether that stage truly
held at each frame, as D records it (``info["stages"]``, from ``sim/stages.py``'s conditions;
runs since the nineteenth session). So the stage the policy is in, and the reward it chases,
are the truth's. It is a diagnosis of the learner, never a way to train shipped weights.
SKILLS_DIR's ``*.yaml`` replace the repository's skills of the same name (other stages);
``--set`` sets CONFIG's single-valued settings, as ``ember-tamp train --set`` does.

Evaluate the run as any other: ``ember-tamp eval skills --methods ember --rows ROWS --weights
OUT_RUN/model.safetensors``; its own frames with ``own_frames.py OUT_RUN SKILL 1``.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any

import torch
from torch.nn import functional as F

from ember_tamp.learning import losses
from ember_tamp.learning.config import LearnerConfig
from ember_tamp.learning.trainer import Trainer, adopt_pretraining
from ember_tamp.paths import resolve
from ember_tamp.planning.domain import load_domain
from ember_tamp.skillspec import load_skills


def true_head_losses(
    trainer: Trainer, stage: str, z: torch.Tensor, a: torch.Tensor, r: torch.Tensor
) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """A stage's classifier, Eq. 4 and value-head losses, with the truth as label and reward.

    On windows z (B, L + 1, feat) and a (B, L, 5); r (B, L + 1) is whether the stage truly holds
    at each frame. ``true_reward.py`` uses it too, for a final stage alone.
    """
    cfg, model, space = trainer.cfg, trainer.model, trainer.space
    feat = z.shape[-1]
    z_all, r_all = z.reshape(-1, feat), r.reshape(-1)
    # The classifier on the true labels, both classes weighted equally (as Eq. 3).
    share = r_all.mean().clamp(1e-3, 1 - 1e-3)
    weight = torch.where(r_all > 0, 0.5 / share, 0.5 / (1 - share))
    logits = model.R(stage)(z_all)
    cls = (F.binary_cross_entropy_with_logits(logits, r_all, reduction="none") * weight).mean()
    # Eq. 4 with r = the truth in the next frame.
    z_t, z_next, a_t = z[:, :-1].reshape(-1, feat), z[:, 1:].reshape(-1, feat), a.reshape(-1, 5)
    r_next = r[:, 1:].reshape(-1)
    y = losses.q_target(model, stage, z_next, space, cfg.q_actions, cfg.gamma, trainer.generator, r_next)
    q = losses.q_loss(model, stage, z_t, a_t, y)
    target_v = losses.value_target(model, stage, z_t, space, cfg.q_actions, trainer.generator)
    v = F.mse_loss(model.V(stage)(z_t), target_v)
    return cls, q, v


class TrueStagesTrainer(Trainer):
    """The per-skill phase with every stage's reward and classifier taken from the recorded truth."""

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self._labels: dict[tuple[int, str], torch.Tensor] = {}

    def _label(self, index: int, stage: str) -> torch.Tensor:
        """Whether ``stage`` (``skill/name``) truly held at each frame of episode ``index``."""
        key = (index, stage)
        if key not in self._labels:
            reached = self.D.record(index)["info"].get("stages")
            if reached is None:
                raise SystemExit(f"episode {index} has no recorded stage truth: collect it with this session's code")
            name = stage.split("/", 1)[1]
            self._labels[key] = torch.tensor([name in frame for frame in reached], dtype=torch.float32)
        return self._labels[key]

    def _update_latent(self, steps: int, stages: list[str], skill: str) -> dict[str, float]:
        L, B = self.cfg.mpc.L, self.cfg.batch_size
        usable = [e.index for e in self.D.entries if e.length >= L]
        own = [e.index for e in self.D.entries if e.skill == skill and e.length >= L]
        totals: dict[str, float] = {}
        for _ in range(steps):
            z, a = self._windows(usable, B, L)
            dyn = losses.dynamics_loss(self.model.f_T, z, a)
            z, a, at = self._windows_at(own, B, L)  # the heads on the skill's own windows (head_data: skill)
            terms = [
                true_head_losses(self, s, z, a, torch.stack([self._label(i, s)[t : t + L + 1] for i, t in at]))
                for s in stages
            ]
            cls, q, v = (sum(parts, torch.zeros(())) for parts in zip(*terms, strict=True))
            self._step({"dynamics": dyn, "classifier": cls, "q": q, "value": v}, totals, steps)
        return {k: round(val, 4) for k, val in totals.items()}


def main(source: Path, run: Path, name: str, config: Path, skills_dir: Path | None, settings: list[str]) -> None:
    torch.set_num_threads(1)
    domain = load_domain(resolve(Path("domain/ember.pddl")))
    skills = load_skills() | (load_skills(skills_dir) if skills_dir else {})
    cfg = LearnerConfig.load(config).with_settings(settings)
    if not (run / "progress.json").exists():
        adopt_pretraining(source, run, cfg, domain)
    train_and_report(TrueStagesTrainer(cfg, run, domain, skills), name)


def train_and_report(trainer: Trainer, name: str) -> None:
    """Run a diagnosis trainer's per-skill phase for ``name``, a JSON line per trajectory, then its tally."""

    def show(event: dict[str, Any]) -> None:
        if "skill" in event:
            keys = ("skill", "trajectory", "believed", "true", "seconds")
            print(json.dumps({k: event[k] for k in keys}), flush=True)

    trainer.train([name], show)
    state = trainer.progress[name]
    print(f"{name}: {sum(state['truth'])} true successes in {state['trajectories']} trajectories", flush=True)
    trainer.close()


if __name__ == "__main__":
    a, settings = sys.argv[1:], []
    while "--set" in a:
        i = a.index("--set")
        settings.append(a[i + 1])
        del a[i : i + 2]
    main(Path(a[0]), Path(a[1]), a[2], Path(a[3]), Path(a[4]) if len(a) > 4 else None, settings)
