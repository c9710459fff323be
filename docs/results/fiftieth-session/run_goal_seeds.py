"""The end-to-end test's oracle runs over seeds, under the arm's return as it is and as it was.

python docs/results/fiftieth-session/run_goal_seeds.py OUT.jsonl GOAL old|new SEED [SEED ...]

Each run is `tests/test_execution.py`'s `run_goal(GOAL, SEED)`: the goal's start drawn by
`samplers.sample_init` with test objects, the oracle's skills, the truth's grounding. ``old``
runs the return as it was before the fiftieth session (``return_drag.old_arm_reset``). One JSON
line per run: what `test_oracle_reaches_the_paper_goals` asserts (success and belief), its steps
and events. Privileged: a measure of the world and the executive, not of a skill.
"""

import json
import sys
from pathlib import Path

import numpy as np
from return_drag import old_arm_reset  # beside this script, on its path

from ember_tamp.execution.executive import Executive
from ember_tamp.execution.executors import OracleExecutor
from ember_tamp.planning.service import PlanningService
from ember_tamp.skillspec import load_skills
from sim import oracle, samplers
from sim.scene import DeskScene


def main(out: Path, goal: str, which: str, seeds: list[int]) -> None:
    if which == "old":
        oracle.arm_reset = old_arm_reset  # type: ignore[assignment]
    service = PlanningService(Path("domain/ember.pddl"), Path(f"goals/{goal}.pddl"))
    for seed in seeds:
        with DeskScene() as scene:
            types = {o: t for o, t in service.problem.objects.items() if t in ("item", "marker")}
            samplers.sample_init(scene, service.problem.init, types, np.random.default_rng(seed), "test")
            executive = Executive(scene, service, load_skills(), OracleExecutor(), grounding="truth", seed=seed)
            result = executive.run()
        line = {"goal": goal, "return": which, "seed": seed, "success": result.success}
        line |= {"believed": result.believed_success, "steps": result.steps, "events": result.events}
        with out.open("a") as f:
            f.write(json.dumps(line) + "\n")
        print(json.dumps(line), flush=True)


if __name__ == "__main__":
    main(Path(sys.argv[1]), sys.argv[2], sys.argv[3], [int(s) for s in sys.argv[4:]])
