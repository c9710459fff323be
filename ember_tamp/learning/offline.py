"""Networks fitted on the dataset D that an EMBER run collected, collecting nothing.

The paper trains the methods it compares against on EMBER's own data. Three of ours
(``ember-no-dynamics``, ``bee``, ``ember-skill-reward``) are other ways of *using* EMBER's
networks and need no training of their own. ``ember-no-vae`` (Qt-Opt-like) has networks of its
own: for every stage a CNN classifier (Eq. 3: the stage's example images against the frames of
D) and a CNN Q-function (Eq. 4) on the pixels. ``DatasetTrainer`` fits them, skill by skill, on
transitions of the source run's D: ``cfg.dataset_updates`` gradient steps per skill, on the
skill's own trajectories (its random-action ones included), as the paper trains skill-specific
heads on skill-specific data.

With ``method: ember`` (frozen-latent schedule) it refits EMBER itself on the D its run
collected, as the paper's joint schedule ends with a VAE trained on all of D: first
``cfg.dataset_vae_updates`` steps of Eq. 1 on frames of all of D (``losses.vae_loss``, with
``cfg.recon_foreground``), starting from the source run's VAE (ours froze it after 16
random-action trajectories per skill); then, the encoder
frozen and every frame's latent cached, per skill ``cfg.dataset_updates`` steps of Eq. 2 for f_T
(windows of all of D) and Eqs. 3-4 for the skill's fresh heads (windows of its own
trajectories), exactly the per-skill updates of ``Trainer`` without the collecting.

The source's D is opened read-only; the run directory holds only the new weights, the
optimiser, the progress and a JSONL log, so an interrupted fit resumes where it stopped.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import torch

from ember_tamp.errors import BadInput, Problem
from ember_tamp.learning import checkpoint, losses
from ember_tamp.learning.config import LearnerConfig
from ember_tamp.learning.models import to_input, windows_to_input
from ember_tamp.learning.trainer import Event, Trainer, shared_parts, skill_stages
from ember_tamp.planning.domain import DomainSpec
from ember_tamp.skillspec import SkillSpec

CHUNK = 25  # updates between checkpoints
VAE_CHUNK = 100
SHAPE_KEYS = ("cameras", "image_size", "z_dim", "cue", "channels", "hidden")  # what the source's shared model fixes


class DatasetTrainer(Trainer):
    """Fits ``ember-no-vae``'s pixel heads, or refits EMBER, on another run's D; collects nothing."""

    def __init__(
        self,
        cfg: LearnerConfig,
        run: Path,
        source: Path,
        domain: DomainSpec,
        skills: dict[str, SkillSpec],
    ) -> None:
        if cfg.method not in ("ember-no-vae", "ember"):
            raise BadInput(
                Problem(
                    f"--dataset fits the networks of a method that has its own; {cfg.method!r} runs on EMBER's "
                    "weights (ember-no-dynamics, bee and ember-skill-reward are evaluated with them directly); "
                    "use `method: ember-no-vae` (or `method: ember` to refit EMBER) in the configuration"
                )
            )
        if cfg.method == "ember" and cfg.schedule != "frozen-latent":
            raise BadInput(Problem("--dataset refits EMBER's heads on a frozen latent: use `schedule: frozen-latent`"))
        if cfg.dataset_updates < 1:
            raise BadInput(Problem("--dataset needs `dataset_updates` (gradient steps per skill) in the configuration"))
        if not (source / "data" / "manifest.jsonl").exists():
            raise BadInput(Problem("not a run directory with a dataset (no data/manifest.jsonl)", source))
        if source.resolve() == run.resolve():
            raise BadInput(Problem("--dataset must name another run than --run", source))
        super().__init__(cfg, run, domain, skills, data=source / "data")
        self.source = source
        fitted_on = self.progress.get("_dataset", {}).get("source")
        if fitted_on is not None and Path(fitted_on).resolve() != source.resolve():
            raise BadInput(Problem(f"this fit began on the dataset of {fitted_on}; resume it with that --dataset", run))
        if not self.model.pixels and "_latent" not in self.progress:
            self._adopt_shared_model(source / "model.safetensors", domain)

    def _adopt_shared_model(self, path: Path, domain: DomainSpec) -> None:
        """A fresh refit starts from the source run's f_enc, f_dec and f_T; its heads start fresh."""
        if not path.exists():
            raise BadInput(Problem("refitting EMBER starts from the run's shared model: no model.safetensors", path))
        src, _ = checkpoint.load(path, domain.sha256, self.cfg.cameras)
        changed = [k for k in SHAPE_KEYS if getattr(src.cfg, k) != getattr(self.cfg, k)]
        if changed:
            differs = ", ".join(changed)
            raise BadInput(Problem(f"the run's shared model differs from this configuration in {differs}", path))
        for part in shared_parts(self.model):  # the cue too, fitted on the same D
            getattr(self.model, part).load_state_dict(getattr(src, part).state_dict())
        self.progress["_latent"] = {"from": str(path), "updates": 0, "seconds": 0.0}

    def train(self, names: list[str], on_event: Callable[[Event], None] | None = None) -> dict[str, dict[str, Any]]:
        """Fit the named skills' heads in order (resuming any begun); return their progress."""
        emit = on_event or (lambda e: None)
        self.progress.setdefault("_dataset", {"source": str(self.source), "episodes": len(self.D)})
        if not self.model.pixels:
            self._refit_vae(emit)
        for name in names:
            self._fit_skill(self.skills[name], emit)
        return self.progress

    def _refit_vae(self, emit: Callable[[Event], None]) -> None:
        """Eq. 1 on frames of all of D for ``dataset_vae_updates`` steps, then the encoder frozen."""
        cfg, model, state = self.cfg, self.model, self.progress["_latent"]
        while state["updates"] < cfg.dataset_vae_updates:
            t0 = time.perf_counter()
            chunk = min(VAE_CHUNK, cfg.dataset_vae_updates - state["updates"])
            totals: dict[str, float] = {}
            for _ in range(chunk):
                x = to_input(self.D.sample_frames(cfg.dataset_vae_batch, self.rng))
                vae = losses.vae_loss(model, x, cfg.recon_foreground)
                self._step({"recon": vae["recon"], "beta_kl": cfg.beta * vae["kl"]}, totals, chunk)
            state["updates"] += chunk
            state["seconds"] += time.perf_counter() - t0
            self._checkpoint()
            event = {"phase": "vae", "updates": state["updates"], "of": cfg.dataset_vae_updates, **totals}
            self._record(event, emit)
        self._freeze_latent()

    def _fit_skill(self, spec: SkillSpec, emit: Callable[[Event], None]) -> None:
        cfg = self.cfg
        episodes = {e.index for e in self.D.entries if e.length >= 1 and e.skill == spec.name}
        if not episodes:
            raise BadInput(Problem(f"the dataset has no trajectory of {spec.name} to fit its heads on", self.source))
        state = self.progress.setdefault(spec.name, {"trajectories": 0, "updates": 0, "done": False, "seconds": 0.0})
        state["trajectories"] = len(episodes)
        stages = skill_stages(spec, cfg)
        for s in stages:
            self._add_stage(s)
        self._load_examples(spec)
        while state["updates"] < cfg.dataset_updates:
            t0 = time.perf_counter()
            chunk = min(CHUNK, cfg.dataset_updates - state["updates"])
            if self.model.pixels:
                metrics = self._fit(chunk, stages, episodes)
            else:  # Trainer's per-skill updates: f_T on all of D, the heads on the skill's own windows
                metrics = self._update_latent(chunk, stages, spec.name)
            state["updates"] += chunk
            state["seconds"] += time.perf_counter() - t0
            state["done"] = state["updates"] >= cfg.dataset_updates
            self._checkpoint()
            event = {"skill": spec.name, "updates": state["updates"], "of": cfg.dataset_updates, **metrics}
            self._record(event, emit)
        if not state["done"]:  # a budget already spent when the run resumed
            state["done"] = True
            self._checkpoint()

    def _fit(self, steps: int, stages: list[str], episodes: set[int]) -> dict[str, float]:
        """``steps`` updates of Eqs. 3-4 for ``stages`` on one-step transitions of ``episodes``."""
        model, B = self.model, self.cfg.batch_size
        totals: dict[str, float] = {}
        for _ in range(steps):
            obs, acts = self.D.sample_windows(B, 1, self.rng, among=episodes)
            x = windows_to_input(obs)
            a = self.space.normalize(torch.as_tensor(acts))
            heads = self._head_losses(stages, x, a, lambda s: model.encode(self._pick(self._examples[s])))
            self._step(heads, totals, steps)
        return {k: round(v, 4) for k, v in totals.items()}
