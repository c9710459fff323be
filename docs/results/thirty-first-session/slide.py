"""Measure 1 of the thirty-first session: how far an item slides in a drawer the oracle opens.

Run from the repository root::

    python docs/results/thirty-first-session/slide.py [--ramp N] [--friction F] [--pull-cm V] [--draws 20]

First the hand's lag behind its commanded target at the end of each of 12 steps of
(2, 1, -1) cm from home (the cost of ramping the joint targets). Then each draw samples
rearrange's start on validation objects (object2 lies in the left drawer; seed ``[draw, 77]``),
the oracle opens the left drawer, the arm goes home, and the oracle grasps object2. Prints each
draw's position of object2 in the drawer's frame (depth behind the front face) before and after
the opening, and whether the grasp held it; then the mean and largest slide and the grasps that
held. ``--ramp`` overrides ``physics.ramp`` of sim/scene.yaml (1: the arm's joint targets set at
once, the world before this session), ``--friction`` the drawer bottom's lateral friction
(PyBullet's default 0.5), ``--pull-cm`` the oracle's pull per step (2.5).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import pybullet as p

from ember_tamp import paths
from ember_tamp.planning.domain import load_domain
from ember_tamp.planning.lint import load_problem
from sim import oracle, samplers
from sim.config import SceneConfig, load_config
from sim.scene import DeskScene


def with_ramp(ramp: int | None) -> SceneConfig:
    """The scene's configuration, with ``physics.ramp`` replaced where given."""
    cfg = load_config()
    return cfg if ramp is None else cfg.replace("physics", ramp=ramp)


def lag_cm(scene: DeskScene) -> list[float]:
    """The hand's distance from its commanded target after each of 12 steps of (2, 1, -1) cm."""
    scene.reset_world()
    out = []
    for _ in range(12):
        scene.step([2.0, 1.0, -1.0, 0.0, 0.0])
        out.append(round(100 * float(np.linalg.norm(scene.ee_pose()[0] - scene.target_pos)), 2))
    return out


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--ramp", type=int, default=None)
    ap.add_argument("--friction", type=float, default=None)
    ap.add_argument("--pull-cm", type=float, default=2.5)
    ap.add_argument("--draws", type=int, default=20)
    args = ap.parse_args()
    domain = load_domain(paths.resolve(Path("domain/ember.pddl")))
    problem = load_problem(paths.resolve(Path("goals/rearrange.pddl")), domain)
    types = {o: t for o, t in problem.objects.items() if t in ("item", "marker")}
    slides, held = [], 0
    with DeskScene(with_ramp(args.ramp)) as scene:
        print(f"the hand's lag behind its target, cm, steps 1-12: {lag_cm(scene)}")
        for draw in range(args.draws):
            scene.reset_world()
            samplers.sample_init(scene, problem.init, types, np.random.default_rng([draw, 77]), "val")
            if args.friction is not None:
                link = scene.links["left-drawer"]
                p.changeDynamics(scene.furniture, link, lateralFriction=args.friction, physicsClientId=scene.client)

            def depth() -> float:
                front = scene.drawer_point("left-drawer", (0, 0, 0))
                return float(scene.pose(scene.items["object2"].body)[0][0] - front[0])

            before = depth()
            oracle.run(scene, oracle.open_drawer(scene, "left-drawer", pull_cm=args.pull_cm), max_steps=100)
            oracle.run(scene, oracle.arm_reset(scene), max_steps=100)
            after = depth()
            oracle.run(scene, oracle.grasp(scene, "left-drawer", ("object2",)), max_steps=100)
            got = scene.grasp is not None and scene.grasp.item == "object2"
            held += got
            slides.append(abs(after - before))
            print(
                f"draw {draw}: {100 * before:.1f} -> {100 * after:.1f} cm behind the front, "
                f"{'held' if got else 'missed'}"
            )
    print(
        f"slide mean {100 * np.mean(slides):.1f} cm, largest {100 * np.max(slides):.1f} cm; "
        f"the grasp held {held} of {args.draws}"
    )


if __name__ == "__main__":
    main()
