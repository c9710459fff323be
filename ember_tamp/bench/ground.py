"""``ember-tamp bench ground``: grounding every atom of one observation.

With the grounder, the observation is encoded once and each of the registry's stage classifiers
runs once on that latent. The naive way grounds one atom at a time, encoding the observation
for each of its classifiers. Paper-sized model (random weights: the timing does not depend on
them), the registry's bindings, the default four cameras.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import torch

from ember_tamp.bench import median_ms
from ember_tamp.grounding.grounder import Grounder
from ember_tamp.grounding.registry import load_registry, stage_keys
from ember_tamp.learning.config import LearnerConfig
from ember_tamp.learning.models import EmberModel


def run() -> dict[str, Any]:
    bindings = load_registry()
    model = EmberModel(LearnerConfig())
    for s in stage_keys(bindings):
        model.add_stage(s)
    grounder = Grounder(model, bindings)
    obs = np.random.default_rng(0).integers(0, 255, (4, 64, 64, 3), dtype=np.uint8)

    @torch.no_grad()
    def naive() -> list[float]:
        return [max(float(model.success_prob(model.encode(obs[None]), s)[0]) for s in b.stages) for b in bindings]

    fast = median_ms(lambda: grounder.ground(obs))
    slow = median_ms(naive)
    return {
        "ground_ms": round(fast, 2),
        "naive_ground_ms": round(slow, 2),
        "speedup": round(slow / fast, 1),
        "atoms": len(bindings),
        "classifiers": len(stage_keys(bindings)),
        "threads": torch.get_num_threads(),
    }
