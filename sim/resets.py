"""The paper's reset strategies: how the desk is made ready for another try of a skill.

On the real robot a reset is a short scripted motion (push the opened drawer shut again, lift
the placed object back up). Here each is the corresponding oracle controller, run through the
same 5-D action interface, followed by the arm's return home; when a reset cannot restore the skill's
start (an item fell off the desk, say), the start sampler sets the desk again, as the paper's
person does "once every few hours".
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from sim import oracle
from sim.scene import DeskScene

Reset = Callable[[DeskScene, tuple[str, ...]], oracle.Controller]

RESETS: dict[str, Reset] = {
    # Opening a drawer or the cabinet: push it closed again.
    "open-left-drawer": lambda s, t: oracle.close_drawer(s, "left-drawer"),
    "open-right-drawer": lambda s, t: oracle.close_drawer(s, "right-drawer"),
    "open-cabinet": lambda s, t: oracle.close_cabinet(s),
    # Closing: pull the drawer open again; the cabinet is re-opened by the open-cabinet skill.
    "close-left-drawer": lambda s, t: oracle.open_drawer(s, "left-drawer"),
    "close-right-drawer": lambda s, t: oracle.open_drawer(s, "right-drawer"),
    "close-cabinet": lambda s, t: oracle.open_cabinet(s),
    # Inserting a marker: pull it back out of the holder.
    "insert-marker": lambda s, t: oracle.grasp(s, "left-drawer", t),
    # Grasping: open the gripper over the location, dropping the object back.
    "grasp-from-desk": lambda s, t: oracle.place(s, "desk", t),
    "grasp-from-left-drawer": lambda s, t: oracle.place(s, "left-drawer", t),
    "grasp-from-right-drawer": lambda s, t: oracle.place(s, "right-drawer", t),
    # Placing: close the gripper on the object again and lift it.
    "place-on-desk": lambda s, t: oracle.grasp(s, "desk", t),
    "place-in-cabinet": lambda s, t: oracle.grasp(s, "cabinet", t),
    "place-in-left-drawer": lambda s, t: oracle.grasp(s, "left-drawer", t),
    "place-in-right-drawer": lambda s, t: oracle.grasp(s, "right-drawer", t),
}
"""One reset per PDDL action, as the paper's appendix lists them."""


def reset_after(scene: DeskScene, action: str, targets: tuple[str, ...] = (), max_steps: int = 100) -> int:
    """Run the reset of ``action``; return the steps it took (the arm is homed after it)."""
    steps = oracle.run(scene, RESETS[action](scene, targets), max_steps)
    return steps + oracle.run(scene, oracle.go_home(scene), max_steps)


def approach(
    scene: DeskScene,
    action: str,
    targets: tuple[str, ...],
    rng: np.random.Generator,
    jitter_cm: float = 4.0,
    height_cm: float = 8.0,
    share: float = 1.0,
) -> oracle.Controller:
    """Move the arm to where the paper's reset motion leaves it: at the skill's site, jittered.

    On the paper's robot a training trajectory starts where the last one (or its reset) ended:
    the re-opened drawer's handle, the re-opened gripper just above the dropped object, the
    object lifted back up over its place. Starting every training trajectory from home instead
    asks random exploration to find the site first. This is that reset's end, as a scripted
    Cartesian motion (up, across, down to a jittered point near the site); none of its actions
    enter D. The point is jittered by up to ``jitter_cm`` horizontally and 3 cm vertically; a
    grasp's lies ``height_cm`` above the item's centre. With ``share`` < 1 the motion stops that
    share of the way along its path (by length), between home and the site.
    """
    jitter = rng.uniform(-1.0, 1.0, 3) * np.array([jitter_cm / 100, jitter_cm / 100, 0.03])
    verb, _, where = action.partition("-")
    where = where.removeprefix("from-").removeprefix("on-").removeprefix("in-")
    if verb in ("open", "close"):
        site, grip = oracle.handle_point(scene, where) + np.array([0.0, 0.0, 0.05]), oracle.OPEN
    elif verb == "grasp" and targets:
        item = str(rng.choice(list(targets)))
        site, grip = scene.pose(scene.items[item].body)[0] + np.array([0.0, 0.0, height_cm / 100]), oracle.OPEN
    elif verb == "place" and scene.grasp is not None and scene.grasp.item is not None:
        spot = oracle._free_spot(scene, where, scene.grasp.item)
        site, grip = spot + np.array([0.0, 0.0, 0.12]), oracle.CLOSE
    elif verb == "insert":
        site, grip = scene.pose(scene.holder)[0] + np.array([0.0, 0.0, 0.17]), oracle.CLOSE
    else:
        return
    site = site + jitter
    yaw = scene.target_yaw
    waypoints = [
        np.array([*scene.target_pos[:2], oracle.SAFE_Z]),
        np.array([site[0], site[1], max(oracle.SAFE_Z, site[2])]),
        site,
    ]
    tols, steps = (0.03, 0.02, 0.01), (30, 30, 20)
    if share < 1.0:
        waypoints, tols, steps = _part_of(scene.target_pos, waypoints, share), (0.02,) * 3, (30,) * 3
    for point, tol, n in zip(waypoints, tols, steps, strict=False):
        yield from oracle.go(scene, point, yaw, grip, tol=tol, max_steps=n)


def solve_part(
    scene: DeskScene, action: str, targets: tuple[str, ...], share: float, goal: tuple[str, ...], max_steps: int = 150
) -> int:
    """Run ``action``'s scripted solution (``oracle.ORACLES``) for ``share`` of its steps to ``goal``; return them.

    A reverse curriculum's start (``reset_solve``): the solution is run once from a snapshot to
    count the steps until the stage condition ``goal`` (``sim/stages.py``) first holds, the scene
    is put back, and the solution runs again for that share of them. The learner sees none of its
    actions, only where it leaves the scene (the hand on a handle, the door part way up, the
    marker lowered over the holder).
    """
    from sim import stages

    snap = scene.snapshot()
    solution = oracle.ORACLES[action](scene, targets)
    total = oracle.run(scene, solution, max_steps, until=lambda: stages.stage_holds(scene, goal))
    scene.restore(snap)
    scene.forget(snap)
    return oracle.run(scene, oracle.ORACLES[action](scene, targets), int(share * total))


def _part_of(start: np.ndarray, waypoints: list[np.ndarray], share: float) -> list[np.ndarray]:
    """The waypoints of the path from ``start`` through ``waypoints`` up to ``share`` of its length."""
    legs = [float(np.linalg.norm(b - a)) for a, b in zip([start, *waypoints[:-1]], waypoints, strict=True)]
    left = share * sum(legs)
    out: list[np.ndarray] = []
    for a, b, leg in zip([start, *waypoints[:-1]], waypoints, legs, strict=True):
        if left <= leg:
            return [*out, a + (b - a) * (left / leg if leg > 0 else 0.0)]
        out.append(b)
        left -= leg
    return out
