"""Whether each oracle controller's effect survives the arm's return home, as the executive runs it.

Run from the repository root::

    python docs/results/oracle_home_probe.py [TRIALS] [SPLIT] [SEED]      # defaults: 5 test 0

For every Table 1 row, ``TRIALS`` of its ``eval skills`` starts: the oracle's controller run to
its end (as ``eval skills --methods oracle`` runs it, which judges there), then the arm reset the
executive does after every skill (``oracle.arm_reset``), judged again. Under truth
grounding the executive stops a skill as soon as its effect holds; under the classifiers'
grounding (and wherever nothing stops it early) the controller runs to its end, so an effect it
undoes on the way out is lost.
"""

from __future__ import annotations

import sys

from ember_tamp import paths
from ember_tamp.evaluation import judge_skill, trial_world
from ember_tamp.planning.domain import load_domain
from sim import oracle, samplers


def main(trials: int, split: str, seed: int) -> None:
    domain = load_domain(paths.DOMAIN)
    print(f"| row | judged at the controller's end | after the arm's return home | (of {trials}) |")
    print("|---|---|---|---|")
    for row in samplers.SKILL_ROWS:
        end = home = 0
        for i in range(trials):
            with trial_world(row, i, split, seed, None) as (scene, start, _):
                oracle.run(scene, oracle.ORACLES[start.action](scene, start.targets), 100)
                end += judge_skill(domain, start.action, start.targets, scene)
                oracle.run(scene, oracle.arm_reset(scene), 100)
                home += judge_skill(domain, start.action, start.targets, scene)
        print(f"| {row} | {end} | {home} | |")


if __name__ == "__main__":
    args = sys.argv[1:]
    main(int(args[0]) if args else 5, args[1] if len(args) > 1 else "test", int(args[2]) if len(args) > 2 else 0)
