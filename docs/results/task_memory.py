"""Resident memory of one process running task trials (docs/results.md, "A fifth session").

Run from the repository root::

    python docs/results/task_memory.py GOAL TRIALS

Runs ``TRIALS`` trials of ``goals/GOAL.pddl`` with the shipped weights (``ember``, test objects,
seed 0) in one process, as ``ember-tamp eval tasks`` does, and prints the process's resident
memory after each trial.
"""

from __future__ import annotations

import sys
import time

from ember_tamp import paths
from ember_tamp.execution.tasks import evaluate_tasks
from ember_tamp.grounding.grounder import Grounder
from ember_tamp.grounding.registry import load_registry
from ember_tamp.planning.domain import load_domain
from ember_tamp.skillspec import load_skills


def rss_mib() -> float:
    return int(open("/proc/self/statm").read().split()[1]) * 4096 / 2**20


def main(goal: str, trials: int) -> None:
    domain = paths.ROOT / "domain" / "ember.pddl"
    weights = paths.ROOT / "weights" / "ember.safetensors"
    grounder = Grounder.from_checkpoint(weights, load_domain(domain).sha256, load_registry())
    t0 = time.time()

    def progress(name: str, i: int, wins: int) -> None:
        print(f"{name} trial {i}: {time.time() - t0:.0f} s, resident {rss_mib():.0f} MiB", flush=True)

    goals = [paths.ROOT / "goals" / f"{goal}.pddl"]
    evaluate_tasks(
        domain, goals, "ember", trials, "test", 0, load_skills(), model=grounder.model, grounder=grounder,
        progress=progress,
    )  # fmt: skip


if __name__ == "__main__":
    main(sys.argv[1], int(sys.argv[2]))
