"""``ember-tamp bench ground``: grounding every atom of one observation.

The default grounder reads the registry's ``head: true`` atoms with the grounding heads, all of
them in one pass; the naive way runs the heads once for each atom. The paper's binding
(``--stages``) encodes the observation once and runs each stage classifier once on that latent;
its naive way encodes again for each classifier of each atom. Random weights of the shipped
sizes (the timing does not depend on them), the registry's bindings, the default four cameras.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import torch

from ember_tamp.bench import median_ms
from ember_tamp.grounding import heads as hd
from ember_tamp.grounding.grounder import Grounder
from ember_tamp.grounding.registry import load_registry, stage_keys
from ember_tamp.learning.config import LearnerConfig
from ember_tamp.learning.models import EmberModel, skill_of


def run() -> dict[str, Any]:
    bindings = load_registry()
    cfg = LearnerConfig()
    model = EmberModel(cfg)
    for s in stage_keys(bindings):
        model.add_stage(s)
    shape = hd.HeadsConfig()
    atoms = [b.atom for b in bindings]
    heads = hd.Heads(
        hd.GroundingNet(len(cfg.cameras), len(atoms), shape.channels, shape.hidden), atoms, cfg.cameras, {}
    )
    by_heads = Grounder(model, bindings, heads=heads)
    by_stages = Grounder(model, bindings)
    obs = np.random.default_rng(0).integers(0, 255, (len(cfg.cameras), 64, 64, 3), dtype=np.uint8)

    @torch.no_grad()
    def naive_heads() -> list[float]:
        return [float(heads.logits(obs[None])[b.atom][0]) for b in bindings if b.head]

    @torch.no_grad()
    def naive_stages() -> list[float]:
        return [
            max(float(model.success_prob(model.encode(obs[None], skill_of(s)), s)[0]) for s in b.stages)
            for b in bindings
        ]

    fast, slow = median_ms(lambda: by_heads.ground(obs)), median_ms(naive_heads)
    fast_stages, slow_stages = median_ms(lambda: by_stages.ground(obs)), median_ms(naive_stages)
    return {
        "ground_ms": round(fast, 2),
        "naive_ground_ms": round(slow, 2),
        "speedup": round(slow / fast, 1),
        "atoms": len(bindings),
        "read_by_heads": sum(s == "heads" for s in by_heads.sources),
        "stages_ground_ms": round(fast_stages, 2),
        "naive_stages_ground_ms": round(slow_stages, 2),
        "stages_speedup": round(slow_stages / fast_stages, 1),
        "classifiers": len(stage_keys(bindings)),
        "threads": torch.get_num_threads(),
    }
