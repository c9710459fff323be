"""Whether Algorithm 1 learns a skill when its reward is right (docs/results.md).

Run from the repository root, after a frozen-latent run has finished its pretraining::

    python docs/results/true_reward.py SOURCE_RUN OUT_DIR SKILL [SKILL ...]

Every earlier training failed with classifiers that misread success, so a failed skill could
not say whether the rest of the learner (f_T, Eq. 4's Q-learning, Eq. 5's MPC, the budget)
works. This diagnostic takes the classifier out of the question: for each named skill it runs
the per-skill phase exactly as ``ember-tamp train`` does (the source run's pretraining, the
same configuration and budget), with one change, a privileged one: the skill's single stage
(``ember-skill-reward``: the final stage only) is rewarded by the simulator's truth. Eq. 4's
target uses r = 1 where the final stage truly holds in the next frame, and the stage's
classifier is fitted to the true labels of D's frames (so the policy's stopping rule reads near
truth). It is a diagnosis of the learner, never a way to train shipped weights.

Each skill gets its own run directory ``OUT_DIR/<skill>``; export and evaluate it with::

    ember-tamp export --run OUT_DIR/<skill> --out OUT_DIR/<skill>.safetensors
    python docs/results/no_early_stop.py OUT_DIR/<skill>.safetensors 20 ember-skill-reward <row>
    ember-tamp eval skills --methods ember-skill-reward --rows <row> --trials 20 --objects test --weights ...
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

import torch

from ember_tamp.learning import losses
from ember_tamp.learning.config import LearnerConfig
from ember_tamp.learning.trainer import Trainer, adopt_pretraining
from ember_tamp.paths import resolve
from ember_tamp.planning.domain import load_domain
from ember_tamp.skillspec import SkillSpec, load_skills

sys.path.insert(0, str(Path(__file__).parent))
from pu_experiment import final_stage_truth
from true_stages import train_and_report, true_head_losses


class TrueRewardTrainer(Trainer):
    """The per-skill phase with the final stage's reward and classifier taken from the truth."""

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self._labels: dict[int, torch.Tensor] = {}
        self._spec: SkillSpec | None = None

    def _train_skill(self, spec: SkillSpec, emit: Any) -> None:
        self._spec = spec
        super()._train_skill(spec, emit)

    def _label(self, index: int) -> torch.Tensor:
        """Whether the skill's final stage truly holds in each frame of episode ``index``."""
        if index not in self._labels:
            assert self._spec is not None
            truth = self.D.record(index)["truth"]
            self._labels[index] = torch.tensor([bool(final_stage_truth(self._spec, frozenset(t))) for t in truth])
        return self._labels[index]

    def _update_latent(self, steps: int, stages: list[str], skill: str) -> dict[str, float]:
        cfg, model = self.cfg, self.model
        L, B = cfg.mpc.L, cfg.batch_size
        usable = [e.index for e in self.D.entries if e.length >= L]
        (stage,) = stages
        totals: dict[str, float] = {}
        for _ in range(steps):
            z, a, at = self._windows_at(usable, B, L)
            r = torch.stack([self._label(i)[t : t + L + 1] for i, t in at]).float()
            dyn = losses.dynamics_loss(model.f_T, z, a)
            cls, q, v = true_head_losses(self, stage, z, a, r)
            self._step({"dynamics": dyn, "classifier": cls, "q": q, "value": v}, totals, steps)
        return {k: round(v, 4) for k, v in totals.items()}


CONFIG = Path("configs/ember-cpu.yaml")  # the shipped weights' configuration


def main(source: Path, out: Path, names: list[str]) -> None:
    domain = load_domain(resolve(Path("domain/ember.pddl")))
    skills = load_skills()
    for name in names:
        run = out / name
        cfg = LearnerConfig.load(CONFIG).model_copy(update={"method": "ember-skill-reward"})
        if not (run / "progress.json").exists():
            adopt_pretraining(source, run, cfg, domain)
        train_and_report(TrueRewardTrainer(cfg, run, domain, skills), name)


if __name__ == "__main__":
    main(Path(sys.argv[1]), Path(sys.argv[2]), sys.argv[3:])
