"""Where a learned open or close trial goes (docs/results.md, "A twenty-first session").

Run from the repository root::

    python docs/results/door_trace.py WEIGHTS ROW [TRIALS [SPLIT [START [SKILLS]]]]

ROW is an open or close row (open-cabinet, close-left-drawer, ...), place-in-cabinet or insert-marker. The row's
learned skill runs from `eval skills`' seeded starts (seed 0) for its full 100 steps, never
stopped by its classifier (`run_learned`, as `eval skills` runs it); with START ``site`` the arm is first moved
where the skill's training starts leave it (`resets.approach`, 4 cm jitter), as half of its
training trajectories began; with START a number in (0, 1) it stops that share of the way there
(`reset_path`'s starts); with START ``solveS`` (``solve0.8``) it goes to the site and then runs the
scripted solution for the share S of its steps to the skill's last stage (`reset_solve`'s starts);
SKILLS is the folder of skill files, or one skill's file (default skills/). Per trial it
prints the step its last stage's classifier first fired, the hand's closest approach to the
handle and the step it first came within 10 cm of it (place-in-cabinet: to the point 30 cm above
the desk over the cabinet's centre; insert-marker: horizontally to the holder's centre, and the
step it first came within the ``over holder`` stage's 1.5 cm), the door's angle (a drawer's slide, m) at the start, its
least and greatest on the way and at the end, and the simulator's verdict at step 100. The
handle's position and the angles are the simulator's truth, read for this report only.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import torch

from ember_tamp.evaluation import judge_skill, run_learned, start_action, trial_seed
from ember_tamp.learning import checkpoint
from ember_tamp.planning.domain import load_domain
from ember_tamp.skillspec import load_skills
from sim import oracle, resets, samplers
from sim.scene import DeskScene


def main(weights: Path, row: str, trials: int, split: str, where: str, skills_dir: Path) -> None:
    torch.set_num_threads(1)
    model = checkpoint.load(weights)[0]
    skills, domain = load_skills(skills_dir), load_domain(Path("domain/ember.pddl"))
    spec = skills[start_action(row)]
    index = samplers.SKILL_ROWS.index(row)
    placing, inserting = row == "place-in-cabinet", row == "insert-marker"
    where_is = "cabinet" if placing else "left-drawer" if inserting else row.partition("-")[2]
    label = "the point over the cabinet" if placing else "the holder (across)" if inserting else "the handle"
    within = 0.015 if inserting else 0.10
    wins = 0
    with DeskScene(cameras=tuple(model.cfg.cameras)) as scene:
        for i in range(trials):
            seed = trial_seed(0, index, i, split)
            rng = np.random.default_rng(seed)
            start = samplers.sample_skill(scene, row, rng, split)
            assert start.action is not None
            if where != "home":
                share = 1.0 if where == "site" or where.startswith("solve") else float(where)
                oracle.run(scene, resets.approach(scene, start.action, start.targets, rng, share=share), 80)
            if where.startswith("solve"):  # then part way through the scripted solution (reset_solve's starts)
                goal = spec.stages[-1].when
                resets.solve_part(scene, start.action, start.targets, float(where.removeprefix("solve")), goal)
            angles, gaps, held = [scene.location_q(where_is)], [], []

            def record(
                _t: int, _policy: object, angles: list[float] = angles, gaps: list[float] = gaps, held: list[str] = held
            ) -> None:
                angles.append(scene.location_q(where_is))
                ee = scene.ee_pose()[0]
                if inserting:
                    to_holder = ee - scene.pose(scene.holder)[0]
                    gaps.append(float(np.linalg.norm(to_holder[:2])))
                    carried = scene.grasp is not None and scene.grasp.item is not None
                    held.append(f"{'held' if carried else 'not held'}, hand {100 * to_holder[2]:.0f} cm up")
                    return
                aim = np.array([*scene.cfg.cabinet.center, 0.30]) if placing else oracle.handle_point(scene, where_is)
                gaps.append(float(np.linalg.norm(ee - aim)))

            believed = run_learned(scene, model, spec, "ember", model.cfg.H_test, seed, None, False, record)
            ok = judge_skill(domain, start.action, start.targets, scene)
            wins += ok
            near = next((t for t, g in enumerate(gaps) if g < within), "-")
            there = f" ({held[int(np.argmin(gaps))]}; the marker let go at step {_let_go(held)})" if inserting else ""
            print(
                f"{row} #{i} ({where}): believed at {believed if believed is not None else '-'}; closest to {label} "
                f"{100 * min(gaps):.1f} cm (step {int(np.argmin(gaps))}{there}, "
                f"first within {100 * within:g} cm at {near}); "
                f"{where_is} {angles[0]:.2f}, "
                f"{min(angles):.2f}-{max(angles):.2f} on the way, {angles[-1]:.2f} at the end; success {ok}",
                flush=True,
            )
    print(f"{row} ({where}, {split}): {wins}/{trials}")


def _let_go(held: list[str]) -> int | str:
    return next((t for t, h in enumerate(held) if h.startswith("not")), "-")


if __name__ == "__main__":
    a = [*sys.argv[1:], "", "", "", ""]
    main(Path(a[0]), a[1], int(a[2] or 10), a[3] or "val", a[4] or "home", Path(a[5] or "skills"))
