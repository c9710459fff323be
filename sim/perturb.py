"""Perturbations for robustness tests: the world changes under the robot's feet.

Each returns a sentence saying what it did, or None when it had nothing to act on (for example
``drop`` with an empty gripper). They change the world as a person would, not through the
robot's action interface.
"""

from __future__ import annotations

import numpy as np
import pybullet as p

from sim import truth
from sim.samplers import Placer
from sim.scene import DeskScene

PERTURBATIONS = ("drop", "close", "move")


def drop(scene: DeskScene, rng: np.random.Generator) -> str | None:
    """Knock the held item out of the gripper."""
    if scene.grasp is None or scene.grasp.item is None:
        return None
    name = scene.grasp.item
    scene.release()
    scene.gripper = 0.0
    push = rng.uniform(-0.3, 0.3, size=2)
    p.resetBaseVelocity(
        scene.items[name].body, (float(push[0]), float(push[1]), 0.0), (0, 0, 0), physicsClientId=scene.client
    )
    return f"knocked {name} out of the gripper"


def close(scene: DeskScene, rng: np.random.Generator) -> str | None:
    """Slide an opened drawer shut, or drop the cabinet's door closed."""
    opened = [loc for loc in ("left-drawer", "right-drawer", "cabinet") if truth.opened(scene, loc)]
    if not opened:
        return None
    loc = opened[int(rng.integers(len(opened)))]
    if scene.grasp is not None and scene.grasp.handle == loc:
        scene.release()
    scene.set_location(loc, 0.0)
    return f"closed {loc}"


def move(scene: DeskScene, rng: np.random.Generator) -> str | None:
    """Move a resting item to a free spot on the desk."""
    resting = [n for n in scene.items if truth.location_of(scene, n) is not None]
    if not resting:
        return None
    name = resting[int(rng.integers(len(resting)))]
    placer = Placer(scene, rng, "train")
    for other in scene.items:
        if other != name and truth.location_of(scene, other) == "desk":
            placer.taken.setdefault("desk", []).append(scene.pose(scene.items[other].body)[0][:2])
    r = scene.cfg.desk.region
    xy = placer._spot("desk", lambda: rng.uniform(r.low, r.high))
    body = scene.items[name].body
    _, orn = scene.pose(body)
    p.resetBasePositionAndOrientation(
        body, (float(xy[0]), float(xy[1]), 0.04), orn.tolist(), physicsClientId=scene.client
    )
    return f"moved {name} to the desk"


def perturb(scene: DeskScene, kind: str, rng: np.random.Generator) -> str | None:
    """Apply one perturbation by name."""
    fn = {"drop": drop, "close": close, "move": move}.get(kind)
    if fn is None:
        raise ValueError(f"unknown perturbation {kind!r}; perturbations are {', '.join(PERTURBATIONS)}")
    return fn(scene, rng)
