"""How often random exploration reaches an open skill's stages, from different starts (docs/results.md).

Run from the repository root::

    python docs/results/explore_open.py SKILL START GRIPPER N [persist] [items=K]

``START``: ``site`` (``sim/resets.py``'s ``approach``, as ``reset_start`` does in training:
5 cm above the handle, jittered by ±4 cm) or ``handle`` (the fingers open around the handle,
jittered by ±1 cm, ±0.5 cm in height: where the paper's reset leaves the hand after pushing a
drawer shut). ``GRIPPER``: ``uniform`` (each action's gripper command drawn from {open, close},
as the trainer's random actions) or ``stickyP`` (the last command kept with probability P).
``persist``: the desk is not set again between the N trajectories; only a success is undone by
the skill's reset (the real robot's protocol), the arm going home between them. ``items=K``
(grasps): up to K objects at the site, as many as fit (``samplers.sample_skill``'s ``items``).

N trajectories of 50 uniformly random actions; per stage, the trajectories in which it held at
some step, those that ended in the skill's success, and (``furthest``) how far each trajectory
pulled the drawer (or lifted the door) at most, longest first. The simulator's state is read
throughout: this measures exploration, it trains nothing.
"""

from __future__ import annotations

import json
import sys
from collections.abc import Iterator

import numpy as np

from ember_tamp import paths
from ember_tamp.evaluation import judge_skill
from ember_tamp.planning.domain import load_domain
from ember_tamp.skillspec import find_skill
from sim import oracle, resets, samplers, stages
from sim.scene import DeskScene

LOW, HIGH = np.array([-4.0, -4.0, -4.0, -0.2, 0.0]), np.array([4.0, 4.0, 4.0, 0.2, 1.0])


def at_handle(scene: DeskScene, where: str, rng: np.random.Generator) -> Iterator[np.ndarray]:
    """Up, across, and down to the handle with the fingers open, jittered by about a centimetre."""
    h = oracle.handle_point(scene, where) + rng.uniform(-1, 1, 3) * np.array([0.01, 0.01, 0.005])
    yield from oracle.go(scene, np.array([*scene.target_pos[:2], oracle.SAFE_Z]), 0.0, oracle.OPEN, tol=0.03)
    yield from oracle.go(scene, np.array([h[0], h[1], max(oracle.SAFE_Z, h[2])]), 0.0, oracle.OPEN, tol=0.02)
    yield from oracle.go(scene, h, 0.0, oracle.OPEN, tol=0.005, max_steps=30)


def main(skill: str, start: str, gripper: str, n: int, persist: bool, items: int | None = None) -> dict[str, object]:
    spec, domain = find_skill(skill), load_domain(paths.DOMAIN)
    where = spec.action.partition("-")[2]
    jointed = where in stages.JOINTED  # a drawer or the door, whose travel ``furthest`` reports
    rng = np.random.default_rng(0)
    reached = {s.name: 0 for s in spec.stages}
    ended, travel = 0, []
    with DeskScene() as scene:
        targets: tuple[str, ...] = ()
        for i in range(n):
            if persist and i:
                scene.release()
                oracle.run(scene, oracle.go_home(scene), 60)
            else:
                rng_i = np.random.default_rng([7, i])
                targets = samplers.sample_skill(scene, spec.rows[0], rng_i, "train", items).targets
            if start == "site":
                oracle.run(scene, resets.approach(scene, spec.action, targets, rng), 80)
            elif start == "handle":
                oracle.run(scene, at_handle(scene, where, rng), 100)
            seen: set[str] = set()
            grip, furthest = 0.0, 0.0
            for _ in range(50):
                action = rng.uniform(LOW, HIGH)
                if gripper == "uniform":
                    action[4] = float(rng.integers(2))
                else:
                    keep = float(gripper.removeprefix("sticky"))
                    grip = grip if rng.random() < keep else 1.0 - grip
                    action[4] = grip
                scene.step(action)
                seen |= {s.name for s in spec.stages if stages.stage_holds(scene, s.when)}
                if jointed:
                    furthest = max(furthest, scene.location_q(where))
            travel.append(furthest)
            for name in seen:
                reached[name] += 1
            success = judge_skill(domain, spec.action, targets, scene)
            ended += success
            if persist and spec.stages[-1].name in seen:
                scene.release()
                oracle.run(scene, resets.RESETS[spec.action](scene, targets), 100)
    return {"skill": skill, "start": start, "gripper": gripper, "persist": persist, "items": items, "n": n,
            "reached": reached, "success_at_end": ended,
            "furthest": np.round(np.sort(travel)[::-1], 3).tolist()}  # fmt: skip


if __name__ == "__main__":
    args = sys.argv[1:]
    flags = {a.partition("=")[0]: a.partition("=")[2] for a in args[4:]}
    items = int(flags["items"]) if flags.get("items") else None
    print(json.dumps(main(args[0], args[1], args[2], int(args[3]), "persist" in flags, items)))
