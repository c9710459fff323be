"""Why the shipped heads never read a marker in its holder during a task: the frames, side by side.

Run from the repository root::

    python docs/results/thirtieth-session/inserted_frames.py OUT [TRIALS] [--classifiers]

Two kinds of frames with a marker truly standing in the holder, read by the shipped grounding
heads: (a) the end of the oracle's insert-marker on its own row's start (what the audit and the
heads' rows see), TRIALS starts of the validation objects; (b) a task's: organize-markers run by
the executive with the oracle's skills (seeds 0 .. TRIALS-1), the last frame of every
insert-marker attempt and the frame at home after it, grounded by the truth (which stops a skill
the moment its effect holds, the hand still at the holder) and, with ``--classifiers``, by the
shipped grounding (the oracle's script then runs to its end, as in Table 2's runs). Prints
p(inserted) and the truth for each, and writes each frame's four cameras as OUT/<kind>-<n>.png.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

import numpy as np

from ember_tamp import paths
from ember_tamp.execution.executive import Executive
from ember_tamp.execution.executors import OracleExecutor
from ember_tamp.grounding.grounder import Grounder
from ember_tamp.grounding.registry import load_registry
from ember_tamp.observation import tile, write_image
from ember_tamp.planning.domain import load_domain
from ember_tamp.planning.service import PlanningService
from ember_tamp.skillspec import load_skills
from sim import oracle, samplers, truth
from sim.scene import DeskScene

ATOM = "(inserted ?)"


def main(out: Path, trials: int, grounding: str) -> None:
    out.mkdir(parents=True, exist_ok=True)
    domain = load_domain(paths.DOMAIN)
    grounder = Grounder.from_checkpoint(
        paths.ROOT / "weights" / "ember.safetensors",
        domain.sha256,
        load_registry(),
        heads=paths.ROOT / "weights" / "grounding.safetensors",
    )
    rows: list[tuple[str, np.ndarray, bool]] = []
    with DeskScene(cameras=grounder.cameras) as scene:
        for i in range(trials):  # (a) the row's own start
            start = samplers.sample_skill(scene, "insert-marker", np.random.default_rng([5, 77, i]), "val")
            assert start.action is not None
            oracle.run(scene, oracle.ORACLES[start.action](scene, start.targets), 100)
            rows.append(
                (f"row-{i}-end", scene.render(), any(a.startswith("(inserted") for a in truth.ground_truth(scene)))
            )

        service = PlanningService(paths.DOMAIN, paths.GOALS / "organize-markers.pddl")
        skills = load_skills()

        class Watched(Executive):
            def run_skill(self, step: Any, budget: int, detect: bool = True) -> Any:
                r = super().run_skill(step, budget, detect)
                if step.action == "insert-marker":
                    held = any(a.startswith("(inserted") for a in truth.ground_truth(self.scene))
                    rows.append((f"task-{grounding}-{seed}-{self.t}-end", self.scene.render(), held))
                    self._after_insert = True
                return r

            def ground(self, predicted: frozenset[str], *args: Any) -> Any:
                if getattr(self, "_after_insert", False):
                    held = any(a.startswith("(inserted") for a in truth.ground_truth(self.scene))
                    rows.append((f"task-{grounding}-{seed}-{self.t}-home", self.scene.render(), held))
                    self._after_insert = False
                return super().ground(predicted, *args)

        types = {o: t for o, t in service.problem.objects.items() if t in ("item", "marker")}
        for seed in range(trials):  # (b) inside a task
            samplers.sample_init(scene, service.problem.init, types, np.random.default_rng(seed), "val")
            by = {"grounding": grounding, "grounder": grounder if grounding == "classifiers" else None}
            Watched(scene, service, skills, OracleExecutor(), **by).run()

    readings = grounder.read(np.stack([obs for _, obs, _ in rows]))
    print("| frame | marker in the holder (truth) | p(inserted) |")
    print("|---|---|---|")
    for (name, obs, held), reading in zip(rows, readings, strict=True):
        p = next(r.p for r in reading if r.atom == ATOM)
        print(f"| {name} | {held} | {p:.3f} |")
        write_image(out / f"{name}.png", tile(obs))


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if a != "--classifiers"]
    main(Path(args[0]), int(args[1]) if len(args) > 1 else 3, "classifiers" if "--classifiers" in sys.argv else "truth")
