"""How often random motion finishes a skill from starts part way through its scripted solution.

Run from the repository root::

    python docs/results/solve_probe.py SKILL SHARE N [KEEP] [RAMP]

N training starts of SKILL (training objects, seed 0): the training reset's approach
(``sim/resets.py``), then the scripted solution for SHARE of its steps to the skill's last stage
(``resets.solve_part``, what ``reset_solve`` does in training), then 100 uniformly random actions
as Table 1's ``random`` column draws them (``evaluation.run_random``), the gripper command repeating
the one before it with probability KEEP (default 0.97, ``mpc.gripper_keep``; it starts as the
robot's command), in the scene of ``sim/scene.yaml`` or, with RAMP, that scene with
``physics.ramp`` set to it (1: the scene before the thirty-first session). Prints, per start, whether the
last stage held at the start and whether the skill succeeded by the simulator's truth at the end;
this measures the starts, it trains nothing.
"""

from __future__ import annotations

import sys

import numpy as np

from ember_tamp import paths
from ember_tamp.evaluation import judge_skill, run_random
from ember_tamp.planning.domain import load_domain
from ember_tamp.skillspec import find_skill
from sim import oracle, resets, samplers, stages
from sim.config import load_config
from sim.scene import DeskScene


def main(skill: str, share: float, n: int, keep: float = 0.97, ramp: int | None = None) -> tuple[int, int]:
    """(starts already at the last stage, successes at the end), of ``n``."""
    spec, domain = find_skill(skill), load_domain(paths.DOMAIN)
    rng = np.random.default_rng(0)
    at_goal = ended = 0
    config = load_config() if ramp is None else load_config().replace("physics", ramp=ramp)
    with DeskScene(config) as scene:
        for i in range(n):
            start = samplers.sample_skill(scene, spec.rows[i % len(spec.rows)], rng, "train")
            oracle.run(scene, resets.approach(scene, spec.action, start.targets, rng), 80)
            steps = resets.solve_part(scene, spec.action, start.targets, share, spec.stages[-1].when)
            there = stages.stage_holds(scene, spec.stages[-1].when)
            at_goal += there
            run_random(scene, 100, [0, i], keep)
            ok = judge_skill(domain, spec.action, start.targets, scene)
            ended += ok
            print(f"{i}: {steps} scripted steps, at the last stage {there}; success at the end {ok}", flush=True)
    print(f"{skill} share {share}: at the last stage {at_goal}, succeeded {ended}, of {n}")
    return at_goal, ended


if __name__ == "__main__":
    args = sys.argv[1:]
    main(
        args[0],
        float(args[1]),
        int(args[2]),
        float(args[3]) if len(args) > 3 else 0.97,
        int(args[4]) if len(args) > 4 else None,
    )
