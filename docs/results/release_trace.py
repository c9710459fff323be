"""When a place skill lets the item go (docs/results.md, "A twenty-sixth session" and after).

Run from the repository root::

    python docs/results/release_trace.py WEIGHTS [TRIALS [told|- [SKILL_YAML]]]

Runs a learned place skill (place-in-cabinet, or the skill SKILL_YAML defines, on its first row)
from `eval skills`' validation starts (seed 0), each trial in a world of its own, for its full
100 steps, never stopped (with ``told``, its stages read from the simulator's truth, as
``reward: truth`` trains them; ``-``: its own classifiers), and prints per trial the frames at
which its first stage truly held (the item held over the site), the first frame the item was no
longer held, the simulator's verdict at step 100, and the frame at which the skill's own stop
rule would have stopped it with the verdict there, which is what `eval skills` counts (the
truth is read for this report only; reports written before the twenty-seventh session lack
that last clause). SKILL_YAML is a skill's file in place of skills/<name>.yaml (its ``mpc:``
settings, say).
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

import torch

from ember_tamp.evaluation import judge_skill, run_learned, trial_world
from ember_tamp.learning import checkpoint
from ember_tamp.planning.domain import load_domain
from ember_tamp.skillspec import load_skill, load_skills
from sim.stages import stage_holds
from sim.truth import ground_truth

SKILL = "place-in-cabinet"


def trace(model: Any, spec: Any, domain: Any, i: int, told: bool) -> str:
    row = spec.rows[0]
    site = row.removeprefix("place-").removeprefix("in-").removeprefix("on-").replace("-", " ")
    over: list[int] = []
    released: list[int] = []
    stopped: list[tuple[int, bool]] = []  # the first frame the stop rule says done, and the verdict there
    with trial_world(row, i, "val", 0, tuple(model.cfg.cameras)) as (scene, start, trial):

        def look(t: int, policy: Any) -> None:
            atoms = ground_truth(scene)
            if stage_holds(scene, spec.stages[0].when, atoms):
                over.append(t)
            if "(grasped robot)" not in atoms:
                released.append(t)
            if policy.succeeded and not stopped:
                stopped.append((t, judge_skill(domain, row, start.targets, scene)))

        run_learned(scene, model, spec, "ember", model.cfg.H_test, trial, None, False, look, told)
        placed = judge_skill(domain, row, start.targets, scene)
    let_go = released[0] if released else "never"
    stop = f"stopped at {stopped[0][0]}, placed there {stopped[0][1]}" if stopped else "never stopped"
    return f"#{i}: over the {site} at frames {over or '-'}; the item let go at {let_go}; placed {placed}; {stop}"


def main(weights: Path, trials: int, told: bool, skill_yaml: Path | None) -> None:
    torch.set_num_threads(1)
    model = checkpoint.load(weights)[0]
    spec = load_skill(skill_yaml) if skill_yaml is not None else load_skills()[SKILL]
    domain = load_domain(Path("domain/ember.pddl"))
    for i in range(trials):
        print(trace(model, spec, domain, i, told), flush=True)


if __name__ == "__main__":
    a = sys.argv[1:]
    main(Path(a[0]), int(a[1]) if len(a) > 1 else 10, a[2:3] == ["told"], Path(a[3]) if len(a) > 3 else None)
