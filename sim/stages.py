"""When a stage of a skill holds, in terms of the simulator's privileged state.

The ``when`` lines of ``skills/<name>.yaml`` use this small vocabulary; all lines must hold:

- ``holds (ATOM)`` / ``not (ATOM)``: a ground-truth atom holds (or not); ``?`` matches any
  argument, as in ``holds (in ? robot)``.
- ``near-handle LOC`` / ``near-handle LOC CM``: the fingertips within 3 cm (or CM cm) of the
  location's handle, nothing held (a wider radius is a reaching stage: ``near-handle cabinet 10``).
- ``holding-handle LOC``: the gripper holds that handle.
- ``around-item LOC``: the open gripper straddles an item resting at LOC, at grasping height.
- ``over LOC`` / ``over holder``: an item held, the hand above the location's (or holder's)
  opening. ``over holder CM``: and the held item's lower end at most CM cm above the holder's
  base (a stage low over the cup, on the way down into it: the cup is 5 cm tall).
- ``lifted``: the held item is at least 5 cm above the surface it was taken from.
- ``shut LOC``: the drawer pushed all the way in, or the door down (not merely ajar).
- ``past LOC Q``: the drawer pulled out further than Q metres, or the door lifted past Q
  radians (a stage on the way to open: ``past left-drawer 0.06``).
- ``below LOC Q``: the drawer out less than Q metres, or the door lowered under Q radians (a
  stage on the way to shut: ``below cabinet 1.35``, the lid tipped forward of where it stays
  open).

This module serves ``ember-tamp examples`` alone: it is how the simulator stands in for the
person who photographs successes. Nothing learned reads it.
"""

from __future__ import annotations

import re

import numpy as np

from sim import oracle, truth
from sim.scene import DeskScene

CONDITIONS = ("holds", "not", "near-handle", "holding-handle", "around-item", "over", "lifted", "shut", "past", "below")
NEAR = 0.03  # m: ``near-handle LOC`` without a radius
#: The locations with a joint (a drawer's slide, the door's hinge), which ``past`` and ``below`` read.
JOINTED = ("left-drawer", "right-drawer", "cabinet")


def check_when(line: str) -> str | None:
    """A message if ``line`` is not in the vocabulary, else None."""
    head = line.split(" ", 1)[0]
    if head not in CONDITIONS:
        return f"unknown stage condition {head!r}; conditions are {', '.join(CONDITIONS)}"
    if head in {"holds", "not"} and not re.fullmatch(r"(holds|not) \([a-z-]+( [a-z0-9?-]+)*\)", line):
        return f"expected '{head} (predicate arg ...)', got {line!r}"
    if head == "near-handle":
        where, _, cm = line.removeprefix("near-handle ").partition(" ")
        if where not in JOINTED or not re.fullmatch(r"(\d+(\.\d+)?)?", cm):
            return (
                f"expected 'near-handle LOCATION [CM]' with LOCATION one of {', '.join(JOINTED)} and CM a "
                f"number of centimetres, got {line!r}"
            )
    if head == "over":
        where, _, cm = line.removeprefix("over ").partition(" ")
        if cm and (where != "holder" or not re.fullmatch(r"\d+(\.\d+)?", cm)):
            return f"expected 'over LOCATION' or 'over holder CM' with CM a number of centimetres, got {line!r}"
    if head in {"past", "below"}:
        where, _, q = line.removeprefix(f"{head} ").partition(" ")
        if where not in JOINTED or not re.fullmatch(r"\d+(\.\d+)?", q):
            where_one_of = f"LOCATION one of {', '.join(JOINTED)}"
            return f"expected '{head} LOCATION Q' with {where_one_of} and Q a number, got {line!r}"
    return None


def atom_matches(pattern: str, atoms: frozenset[str]) -> bool:
    regex = "^" + re.escape(pattern).replace(r"\?", r"[a-z0-9-]+") + "$"
    return any(re.match(regex, a) for a in atoms)


def holds(scene: DeskScene, line: str, atoms: frozenset[str] | None = None) -> bool:
    """Whether one ``when`` line holds in the scene now."""
    head, _, arg = line.partition(" ")
    if head in {"holds", "not"}:
        atoms = truth.ground_truth(scene) if atoms is None else atoms
        return atom_matches(arg, atoms) == (head == "holds")
    ee, _ = scene.ee_pose()
    if head == "near-handle":
        where, _, cm = arg.partition(" ")
        radius = float(cm) / 100 if cm else NEAR
        return scene.grasp is None and float(np.linalg.norm(ee - oracle.handle_point(scene, where))) < radius
    if head == "shut":
        return truth.shut(scene, arg)
    if head in {"past", "below"}:
        where, _, q = arg.partition(" ")
        joint = scene.location_q(where)
        return joint > float(q) if head == "past" else joint < float(q)
    if head == "holding-handle":
        return scene.grasp is not None and scene.grasp.handle == arg
    if head == "around-item":
        if scene.grasp is not None or scene.gripper > 0.5:
            return False
        for name in scene.items:
            if truth.location_of(scene, name) == arg:
                pos, _ = scene.pose(scene.items[name].body)
                lo, _ = scene.aabb(scene.items[name].body)
                if np.linalg.norm((ee - pos)[:2]) < 0.025 and ee[2] < lo[2] + 0.05:
                    return True
        return False
    if head == "over":
        if scene.grasp is None or scene.grasp.item is None:
            return False
        where, _, cm = arg.partition(" ")
        if not _over(scene, where, ee):
            return False
        if not cm:
            return True
        lo, _ = scene.aabb(scene.items[scene.grasp.item].body)
        hpos, _ = scene.pose(scene.holder)
        return bool(lo[2] - hpos[2] <= float(cm) / 100)
    if head == "lifted":
        if scene.grasp is None or scene.grasp.item is None:
            return False
        lo, _ = scene.aabb(scene.items[scene.grasp.item].body)
        return bool(lo[2] > 0.05)
    raise ValueError(check_when(line) or line)


def _over(scene: DeskScene, where: str, ee: np.ndarray) -> bool:
    cfg = scene.cfg
    if where == "holder":
        hpos, _ = scene.pose(scene.holder)
        return bool(np.linalg.norm((ee - hpos)[:2]) < 0.015)
    if where == "desk":
        r = cfg.desk.region
        return bool(np.all(ee[:2] >= r.low) and np.all(ee[:2] <= r.high) and ee[2] < 0.12)
    if where == "cabinet":
        (kx, ky), (hx, hy) = cfg.cabinet.center, cfg.cabinet.half_size
        return bool(abs(ee[0] - kx) < hx - 0.03 and abs(ee[1] - ky) < hy - 0.03 and ee[2] < cfg.cabinet.height + 0.1)
    dpos = np.array(scene.drawer_point(where, (cfg.chest.drawer.travel / 2, 0, 0)))
    return bool(abs(ee[0] - dpos[0]) < 0.06 and abs(ee[1] - dpos[1]) < 0.08 and ee[2] < 0.18)


def stage_holds(scene: DeskScene, when: tuple[str, ...], atoms: frozenset[str] | None = None) -> bool:
    """Whether every line of a stage's ``when`` holds (``atoms``: the scene's true atoms, if known)."""
    atoms = truth.ground_truth(scene) if atoms is None else atoms
    return all(holds(scene, line, atoms) for line in when)
