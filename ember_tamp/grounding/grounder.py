"""A checkpoint's classifiers applied to an observation: every bound atom with its probability.

Each atom is read by one source. ``stages``: the observation is encoded once, each stage
classifier the registry uses is evaluated once on that latent, the atom's logit is the largest
of its stages' (any of them firing), calibrated by the weights' Platt scaling (``ember-tamp
calibrate``; the identity without it). ``heads``: a binding with ``head: true`` is read by the
grounding heads (``heads.py``, one pass for all their atoms, calibrated by their own scaling),
unless the grounder is built without them, the paper's binding. ``entry point``: a third-party
binding's ``module:function``, called once as ``function(atom, cameras)`` for a reader of
observation batches (B, n_cameras, H, W, 3) to logits (B,). An atom holds when its probability
passes the paper's 0.5 threshold; with an ``unknown`` band, a probability inside it reads as
unknown, so the executive looks again instead of acting on a guess.
"""

from __future__ import annotations

import importlib
import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import torch

from ember_tamp.errors import BadInput, Problem
from ember_tamp.grounding import calibration as calib
from ember_tamp.grounding.calibration import Platt, calibration_path
from ember_tamp.grounding.registry import Binding, effect_literals, literal_atom, stage_keys
from ember_tamp.learning import checkpoint
from ember_tamp.learning.models import EmberModel
from ember_tamp.triallog import file_sha256

if TYPE_CHECKING:
    from ember_tamp.grounding.heads import Heads
    from ember_tamp.planning.domain import ActionSchema

Reader = Callable[[np.ndarray], np.ndarray]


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
        heads: Heads | None = None,
    ) -> None:
        self.model, self.bindings, self.threshold, self.unknown = model.eval(), bindings, threshold, unknown
        self.calibration = calibration or {}
        self.heads = heads
        self.sources = [self._source(b) for b in bindings]
        by_stages = [b for b, s in zip(bindings, self.sources, strict=True) if s == "stages"]
        missing = [s for s in stage_keys(by_stages) if s not in model.stages]
        if missing:
            raise BadInput(
                Problem(
                    f"the weights have no classifier for stage(s) {', '.join(missing)}; "
                    f"train them with `ember-tamp train --skill {missing[0].split('/')[0]}`"
                )
            )
        if heads is not None:
            heads.require(self.cameras, [b.atom for b, s in zip(bindings, self.sources, strict=True) if s == "heads"])
        self.stages = stage_keys(by_stages)
        self.readers = {
            b.atom: _entry_point(b)(b.atom, self.cameras)
            for b, s in zip(bindings, self.sources, strict=True)
            if s == "entry point"
        }

    def _source(self, b: Binding) -> str:
        if b.entry_point:
            return "entry point"
        if b.head and self.heads is not None:
            return "heads"
        if not b.stages:
            raise BadInput(Problem(f"{b.atom} ({b.source}) is read by the grounding heads only, and none were loaded"))
        return "stages"

    @classmethod
    def from_checkpoint(
        cls,
        path: Path,
        domain_sha256: str,
        bindings: list[Binding],
        calibrated: bool = True,
        heads: Path | None = None,
        **kwargs: object,
    ) -> Grounder:
        """The weights' classifiers, their calibration file unless ``calibrated`` is False, and heads.

        The grounding heads at ``heads`` read the bindings that name them; None: the stages read
        every atom (the paper's binding).
        """
        model, _ = checkpoint.load(path, domain_sha256)
        file = calibration_path(path)
        maps = None
        if calibrated and file.exists():
            maps = calib.load(file, file_sha256(path), [b.atom for b in bindings])
        loaded = None
        wanted = [b.atom for b in bindings if b.head and not b.entry_point]
        if heads is not None and wanted:
            from ember_tamp.grounding import heads as heads_module

            loaded = heads_module.load(heads, model.cfg.cameras, wanted)
        return cls(model, bindings, calibration=maps, heads=loaded, **kwargs)  # type: ignore[arg-type]

    @property
    def cameras(self) -> tuple[str, ...]:
        return self.model.cfg.cameras

    @torch.no_grad()
    def logits(self, obs: np.ndarray) -> dict[str, torch.Tensor]:
        """Every stage classifier's logit for a batch of observations (B, n_cameras, H, W, 3).

        A stage with ensemble members reads the logit of their mean probability, as its skill does.
        """
        if not self.stages:
            return {}
        z = self.model.latents(obs, self.stages)
        return {s: self.model.success_logit(z[s], s) for s in self.stages}

    def atom_logits(self, obs: np.ndarray) -> np.ndarray:
        """Each bound atom's logit, (B, n_bindings).

        For the stages the largest of theirs, before the weights' calibration; the heads' and the
        entry points' as they give them.
        """
        logits = self.logits(obs)
        from_heads = self.heads.logits(obs) if self.heads is not None and "heads" in self.sources else {}
        columns = []
        for b, source in zip(self.bindings, self.sources, strict=True):
            if source == "stages":
                columns.append(torch.stack([logits[s] for s in b.stages]).amax(0).reshape(-1).numpy())
            elif source == "heads":
                columns.append(from_heads[b.atom])
            else:
                columns.append(np.asarray(self.readers[b.atom](obs), dtype=np.float64).reshape(len(obs)))
        return np.stack(columns, axis=1)

    def read(self, obs: np.ndarray) -> list[list[Reading]]:
        """Readings of every bound atom, for each observation of a batch."""
        logits = self.atom_logits(obs)
        identity = Platt()
        maps = [
            self.calibration.get(b.atom, identity) if s == "stages" else identity
            for b, s in zip(self.bindings, self.sources, strict=True)
        ]
        out: list[list[Reading]] = []
        for i in range(len(obs)):
            readings = []
            for j, b in enumerate(self.bindings):
                z = maps[j].apply(float(logits[i, j]))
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
    atom, positive = literal_atom(literal)
    for r in readings:
        if r.atom == atom:
            return r.p if positive else 1.0 - r.p
    raise KeyError(f"no binding grounds {atom}")


def effects_reader(grounder: Grounder, schema: ActionSchema) -> Callable[[np.ndarray], float] | None:
    """The probability that an observation shows the action's effects, as ``grounder`` reads them.

    Those its bindings can tell (``registry.effect_literals``), all of them: the smallest of their
    probabilities. What ``mpc.stop_by: grounding`` stops a skill on: the planner's own grounding
    seeing the skill's effects. None when the bindings read none of the action's effects.
    """
    literals = effect_literals(schema, list(grounder.bindings))
    if not literals:
        return None

    def read(obs: np.ndarray) -> float:
        readings = grounder.ground(obs)
        return min(literal_probability(lit, readings) for lit in literals)

    return read


def _entry_point(b: Binding) -> Callable[[str, tuple[str, ...]], Reader]:
    """A binding's ``module:function``, imported now (it is first needed here), refused by name if absent."""
    assert b.entry_point is not None
    module, _, name = b.entry_point.partition(":")
    try:
        factory = getattr(importlib.import_module(module), name)
    except (ImportError, AttributeError) as exc:
        raise BadInput(
            Problem(f"{b.atom} ({b.source}): entry point {b.entry_point!r} cannot be loaded ({exc})")
        ) from None
    return factory  # type: ignore[no-any-return]
