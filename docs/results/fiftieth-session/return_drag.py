"""What the arm's return does to an item just let go of, in Table 2's runs grounded by the truth.

python docs/results/fiftieth-session/return_drag.py GOAL SPLIT SEED TRIAL [old]

One `eval tasks --methods oracle` trial (its start drawn by `tasks.draw_start`, the executive's
defaults, the truth's grounding), so its outcome is that log's. Per skill: its steps and why it
stopped; after each place or insert-marker, per step of the arm's return, the finger gap, the
hand's and the item's height, and whether the item is held. ``old`` runs the return as it was
before the fiftieth session (``oracle.go_home`` at once after any skill that held no handle).
Privileged: a measure of the world and the executive, not of a skill.
"""

import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np

from ember_tamp.execution.executive import Executive
from ember_tamp.execution.tasks import _executor, draw_start
from ember_tamp.planning.service import PlanningService
from ember_tamp.skillspec import load_skills
from sim import oracle
from sim.scene import DeskScene


class Watched(Executive):
    """The executive, printing each skill and every step of the return after a release."""

    item: str | None = None

    def run_skill(self, step: Any, budget: int, detect: bool = True) -> Any:
        result = super().run_skill(step, budget, detect)
        print(f"t {self.t:4d}  {step}: {result.steps} steps ({result.why})")
        released = step.action.startswith("place-") or step.action == "insert-marker"
        self.item = next(a for a in step.args if a != "robot") if released else None
        return result

    def _act(self, action: np.ndarray, skill: str, stage: str | None) -> None:
        super()._act(action, skill, stage)
        if self.item is not None and skill == "arm-reset":
            sc = self.scene
            z = sc.pose(sc.items[self.item].body)[0][2]
            hand_z = sc.ee_pose()[0][2]
            print(f"         return: gap {sc.finger_gap():.4f} m, hand z {hand_z:.3f}, {self.item} z {z:.3f}")


NEW_ARM_RESET = oracle.arm_reset


def old_arm_reset(scene: DeskScene) -> Iterator[np.ndarray]:
    """The return before the fiftieth session: a handle let go of as now, else home at once."""
    if scene.grasp is not None and scene.grasp.handle is not None:
        yield from NEW_ARM_RESET(scene)
        return
    yield from oracle.go_home(scene)


def main(goal: str, split: str, seed: int, trial: int, old: bool) -> None:
    if old:
        oracle.arm_reset = old_arm_reset  # type: ignore[assignment]
    path = Path(f"goals/{goal}.pddl")
    service = PlanningService(Path("domain/ember.pddl"), path)
    with DeskScene() as scene:
        draw_start(scene, service, path.stem, seed, trial, split)
        executor = _executor("oracle", service.domain.sha256, seed + trial, None)
        result = Watched(scene, service, load_skills(), executor, grounding="truth", seed=seed + trial).run()
        print("success", result.success, result.events)
        for name, it in scene.items.items():
            print(f"  {name} (model {it.model}) ends at", np.round(scene.pose(it.body)[0], 3).tolist())


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4]), sys.argv[5:] == ["old"])
