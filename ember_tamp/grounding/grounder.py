"""A checkpoint's classifiers applied to an observation: every bound atom with its probability.

The observation is encoded once; each stage classifier the registry uses is evaluated once on
that latent; each atom's logit is the largest of its stages' (any of them firing), and its
probability that logit's sigmoid after the atom's calibration (Platt scaling, fitted on labelled
validation states by ``ember-tamp calibrate``; the identity without it). An atom holds at the
paper's 0.5 threshold; with an
``unknown`` band, a probability inside it reads as unknown, so the executive looks again
instead of acting on a guess.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch

from ember_tamp.errors import BadInput, Problem
from ember_tamp.grounding import calibration as calib
from ember_tamp.grounding.calibration import Platt, calibration_path
from ember_tamp.grounding.registry import Binding, stage_keys
from ember_tamp.learning import checkpoint
from ember_tamp.learning.models import EmberModel
from ember_tamp.triallog import file_sha256


@dataclass(frozen=True)
class Reading:
    """One atom as the classifiers read it: ``holds`` is None inside the unknown band."""

    atom: str
    p: float
    holds: bool | None

    def to_json(self) -> dict[str, object]:
        return {"atom": self.atom, "p": round(self.p, 4), "holds": self.holds}


class Grounder:
    """Ground the registry's atoms with a model's stage classifiers."""

    def __init__(
        self,
        model: EmberModel,
        bindings: list[Binding],
        threshold: float = 0.5,
        unknown: tuple[float, float] | None = None,
        calibration: dict[str, Platt] | None = None,
    ) -> None:
        missing = [s for s in stage_keys(bindings) if s not in model.stages]
        if missing:
            raise BadInput(
                Problem(
                    f"the weights have no classifier for stage(s) {', '.join(missing)}; "
                    f"train them with `ember-tamp train --skill {missing[0].split('/')[0]}`"
                )
            )
        self.model, self.bindings, self.threshold, self.unknown = model.eval(), bindings, threshold, unknown
        self.calibration = calibration or {}
        self.stages = stage_keys(bindings)

    @classmethod
    def from_checkpoint(
        cls, path: Path, domain_sha256: str, bindings: list[Binding], calibrated: bool = True, **kwargs: object
    ) -> Grounder:
        """The weights' classifiers, with the calibration file beside them unless ``calibrated`` is False."""
        model, _ = checkpoint.load(path, domain_sha256)
        file = calibration_path(path)
        maps = None
        if calibrated and file.exists():
            maps = calib.load(file, file_sha256(path), [b.atom for b in bindings])
        return cls(model, bindings, calibration=maps, **kwargs)  # type: ignore[arg-type]

    @property
    def cameras(self) -> tuple[str, ...]:
        return self.model.cfg.cameras

    @torch.no_grad()
    def logits(self, obs: np.ndarray) -> dict[str, torch.Tensor]:
        """Every stage classifier's logit for a batch of observations (B, n_cameras, H, W, 3)."""
        z = self.model.encode(obs)
        return {s: self.model.R(s)(z) for s in self.stages}

    def atom_logits(self, obs: np.ndarray) -> np.ndarray:
        """Each bound atom's uncalibrated logit (the largest of its stages'): (B, n_bindings)."""
        logits = self.logits(obs)
        return np.stack(
            [torch.stack([logits[s] for s in b.stages]).amax(0).reshape(-1).numpy() for b in self.bindings], axis=1
        )

    def read(self, obs: np.ndarray) -> list[list[Reading]]:
        """Readings of every bound atom, for each observation of a batch."""
        logits = self.atom_logits(obs)
        identity = Platt()
        out: list[list[Reading]] = []
        for i in range(len(obs)):
            readings = []
            for j, b in enumerate(self.bindings):
                z = self.calibration.get(b.atom, identity).apply(float(logits[i, j]))
                p = 1.0 / (1.0 + math.exp(-max(-60.0, min(60.0, z))))
                holds: bool | None = p > self.threshold
                if self.unknown is not None and self.unknown[0] < p < self.unknown[1]:
                    holds = None
                readings.append(Reading(b.atom, p, holds))
            out.append(readings)
        return out

    def ground(self, obs: np.ndarray) -> list[Reading]:
        """Readings of every bound atom for one observation (n_cameras, H, W, 3)."""
        return self.read(obs[None])[0]


def literal_probability(literal: str, readings: list[Reading]) -> float:
    """The probability of a literal: a bound atom's, or for ``(not ATOM)`` one minus it.

    This is how the paper derives a precondition such as "drawer is not open" from the
    post-condition classifier "drawer is open", with no classifier of its own.
    """
    negated = literal.startswith("(not ")
    atom = literal[5:-1].strip() if negated else literal
    for r in readings:
        if r.atom == atom:
            return 1.0 - r.p if negated else r.p
    raise KeyError(f"no binding grounds {atom}")
