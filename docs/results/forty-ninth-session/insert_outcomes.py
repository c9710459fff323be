"""What each scripted insertion does in Table 2's organize-markers runs grounded by the truth (JSONL out).

python docs/results/forty-ninth-session/insert_outcomes.py OUT.jsonl SPLIT TRIAL [TRIAL ...]

Each trial is `eval tasks --methods oracle`'s (seed 0, its start drawn by `tasks.draw_start`, the
executive's defaults, the truth's grounding), so its outcome is that log's. A line per
insert-marker the executive runs: the markers in the holder before and after, the left drawer's
opening (m) before and after, where the inserted marker ended (the truth's atoms), whether a
marker that stood in the holder before no longer does, and how far (cm) the marker's axis ended
from the holder's centre. Privileged: a measure of the world and the oracle, not of a skill.
"""

import json
import sys
from pathlib import Path
from typing import Any

import numpy as np

from ember_tamp.execution.executive import Executive
from ember_tamp.execution.tasks import _executor, draw_start
from ember_tamp.planning.service import PlanningService
from ember_tamp.skillspec import load_skills
from sim import truth
from sim.scene import DeskScene

SEED = 0
GOAL = Path("goals/organize-markers.pddl")


def markers(scene: DeskScene) -> list[str]:
    return sorted(n for n, it in scene.items.items() if it.kind == "marker")


class Watched(Executive):
    """The executive, noting what every insert-marker does."""

    inserts: list[dict[str, Any]]

    def run_skill(self, step: Any, budget: int, detect: bool = True) -> Any:
        if step.action != "insert-marker":
            return super().run_skill(step, budget, detect)
        scene = self.scene
        before = {m for m in markers(scene) if truth.inserted(scene, m)}
        q0 = scene.location_q("left-drawer")
        result = super().run_skill(step, budget, detect)
        after = {m for m in markers(scene) if truth.inserted(scene, m)}
        target = next(a for a in step.args if a != "robot")
        hpos, _ = scene.pose(scene.holder)
        pos, _ = scene.pose(scene.items[target].body)
        true = truth.ground_truth(scene)
        self.inserts.append(
            {
                "t": self.t,
                "marker": target,
                "in_holder_before": len(before),
                "inserted": target in after,
                "knocked_out": sorted(before - after),
                "drawer_before": round(float(q0), 3),
                "drawer_after": round(float(scene.location_q("left-drawer")), 3),
                "drawer_open_after": "(opened left-drawer)" in true,
                "ended": sorted(a for a in true if f" {target} " in a or a.endswith(f" {target})")),
                "off_centre_cm": round(float(np.linalg.norm(pos[:2] - hpos[:2])) * 100, 1),
                "steps": result.steps,
            }
        )
        return result


def main(out_path: str, split: str, trials: list[int]) -> None:
    skills = load_skills()
    service = PlanningService(Path("domain/ember.pddl"), GOAL)
    with open(out_path, "a") as out:
        for trial in trials:
            with DeskScene() as scene:
                draw_start(scene, service, GOAL.stem, SEED, trial, split)
                executor = _executor("oracle", service.domain.sha256, SEED + trial, None)
                executive = Watched(scene, service, skills, executor, grounding="truth", seed=SEED + trial)
                executive.inserts = []
                result = executive.run()
            record = {"trial": trial, "success": result.success, "events": result.events, "inserts": executive.inserts}
            out.write(json.dumps(record) + "\n")
            out.flush()


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], [int(t) for t in sys.argv[3:]])
