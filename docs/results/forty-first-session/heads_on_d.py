"""How the grounding heads read a skill's own training frames, against the simulator's truth.

Run from the repository root::

    python docs/results/forty-first-session/heads_on_d.py RUN SKILL [HEADS]

Over every trajectory of SKILL in RUN's D (its random-action ones and its MPC ones): per frame,
whether the skill's action truly succeeded there (`evaluation.skill_success` on D's record of the
true atoms, read for this report only) and whether the heads read its effects (what `reward:
grounding` rewards: `Trainer._effects_seen`'s reading, `heads.literals_held`); then the frames
and trajectories each holds in, and both. HEADS defaults to weights/grounding.safetensors.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import torch

from ember_tamp.evaluation import skill_success
from ember_tamp.grounding import heads as heads_module
from ember_tamp.grounding.registry import effect_literals, load_registry
from ember_tamp.learning.config import LearnerConfig
from ember_tamp.learning.dataset import EpisodeStore
from ember_tamp.planning.domain import load_domain
from ember_tamp.skillspec import find_skill


def main(run: Path, skill: str, heads_path: Path) -> None:
    torch.set_num_threads(1)
    domain = load_domain(Path("domain/ember.pddl"))
    action = find_skill(skill).action
    heads = heads_module.load(heads_path, LearnerConfig().cameras, [])  # the cameras every run here used
    literals = effect_literals(domain.actions[action], [b for b in load_registry() if b.atom in heads.atoms])
    D = EpisodeStore(run / "data", readonly=True)
    frames = {"true": 0, "read": 0, "both": 0, "all": 0}
    episodes = {"true": 0, "read": 0, "both": 0, "all": 0}
    for e in (e for e in D.entries if e.skill == skill and e.length > 0):
        record = D.record(e.index)
        targets = record["info"]["targets"]
        true = np.array([skill_success(domain, action, targets, frozenset(a)) for a in record["truth"]])
        read = heads_module.literals_held(heads, literals, D.obs(e.index))
        for key, n, m in (("true", true.sum(), true.any()), ("read", read.sum(), read.any()),
                          ("both", (true & read).sum(), (true & read).any()), ("all", len(true), True)):  # fmt: skip
            frames[key] += int(n)
            episodes[key] += int(m)
    print(f"{run} {skill}: the heads read {', '.join(literals)}")
    for name, c in (("frames", frames), ("trajectories", episodes)):
        precision = c["both"] / c["read"] if c["read"] else float("nan")
        recall = c["both"] / c["true"] if c["true"] else float("nan")
        print(f"  {name}: {c['all']} in all, truly done {c['true']}, read done {c['read']}, both {c['both']} "
              f"(precision {precision:.2f}, recall {recall:.2f})")  # fmt: skip


if __name__ == "__main__":
    args = sys.argv[1:]
    main(Path(args[0]), args[1], Path(args[2]) if len(args) > 2 else Path("weights/grounding.safetensors"))
