"""For Table 2 trials of oracle-grounded: where the belief first parts from the truth (JSONL out).

python docs/results/forty-eighth-session/first_miss.py OUT.jsonl HEADS SPLIT GOAL:TRIAL [GOAL:TRIAL ...]

Each trial is `eval tasks --methods oracle-grounded`'s (seed 0, its start drawn as
`tasks.evaluate_tasks` draws it, the executive's defaults), so its outcome is that log's. A line per
trial: its outcome, and the first three groundings where the belief and the truth differ (the
item atoms; where the robot is aside), with every atom's reading at home and on the skill's last
frame.
"""

import json
import sys
from pathlib import Path
from typing import Any

import numpy as np

from ember_tamp.execution.executive import Executive
from ember_tamp.execution.tasks import _executor, draw_start
from ember_tamp.grounding.grounder import Grounder
from ember_tamp.grounding.registry import GROUNDING_YAML, load_registry
from ember_tamp.planning.service import PlanningService
from ember_tamp.skillspec import load_skills
from sim import truth
from sim.scene import DeskScene

SEED = 0


def relevant(atoms: frozenset[str]) -> set[str]:
    return {a for a in atoms if not a.startswith("(at robot")}


class Watched(Executive):
    """The executive, noting where its belief first parts from the truth."""

    misses: list[dict[str, Any]]
    last_skill: str | None = None

    def run_skill(self, step: Any, budget: int, detect: bool = True) -> Any:
        self.last_skill = str(step)
        return super().run_skill(step, budget, detect)

    def ground(self, predicted: frozenset[str], acted: frozenset[str] = frozenset(), end_frame: Any = None) -> Any:
        believed, why = super().ground(predicted, acted, end_frame)
        true = truth.ground_truth(self.scene)
        wrong, missed = sorted(relevant(believed) - true), sorted(relevant(true) - believed)
        if (wrong or missed) and len(self.misses) < 3:
            frames = [self.scene.render()] + ([] if end_frame is None else [end_frame])
            readings = self.grounder.read(np.stack(frames))
            self.misses.append(
                {
                    "t": self.t,
                    "after": self.last_skill,
                    "believed_not_true": wrong,
                    "true_not_believed": missed,
                    "truth": sorted(relevant(true)),
                    "why": why,
                    "p": {r.atom: [round(each[k].p, 3) for each in readings] for k, r in enumerate(readings[0])},
                }
            )
        return believed, why


def main(out_path: str, heads: str, split: str, jobs: list[str]) -> None:
    skills = load_skills()
    with open(out_path, "a") as out:
        for job in jobs:
            goal_name, trial = job.split(":")[0], int(job.split(":")[1])
            goal = Path(f"goals/{goal_name}.pddl")
            service = PlanningService(Path("domain/ember.pddl"), goal)
            grounder = Grounder.from_checkpoint(
                Path("weights/ember.safetensors"),
                service.domain.sha256,
                load_registry(GROUNDING_YAML),
                heads=Path(heads),
            )
            with DeskScene(cameras=grounder.cameras) as scene:
                draw_start(scene, service, goal.stem, SEED, trial, split)
                executor = _executor("oracle", service.domain.sha256, SEED + trial, grounder.model)
                executive = Watched(
                    scene, service, skills, executor, grounding="classifiers", grounder=grounder, seed=SEED + trial
                )
                executive.misses = []
                result = executive.run()
            record = {
                "goal": goal_name,
                "trial": trial,
                "success": result.success,
                "believed": result.believed_success,
                "events": result.events,
                "misses": executive.misses,
            }
            out.write(json.dumps(record) + "\n")
            out.flush()


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:])
