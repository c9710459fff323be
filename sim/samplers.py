"""Seeded start states: one per skill (the paper's skill descriptions) and one per task.

A start is set up by placing bodies and setting joints (as a person resets a real desk), then
letting the physics settle. The objects come from one split of ``sim/objects.yaml``: ``train``
for learning, ``val`` for choosing, ``test`` for evaluation (novel, never seen in training).
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import pybullet as p
import yaml

from sim.config import SCENE_YAML
from sim.scene import DeskScene

SPLITS = ("train", "val", "test")
DRAWERS = ("left-drawer", "right-drawer")
SETTLE_SUBSTEPS = 120
MIN_GAP = {"desk": 0.075, "cabinet": 0.07, "left-drawer": 0.05, "right-drawer": 0.05}  # between item centres


@functools.lru_cache(maxsize=1)
def _splits() -> dict[str, Any]:
    doc: dict[str, Any] = yaml.safe_load(SCENE_YAML.with_name("objects.yaml").read_text())
    return doc


def object_models(split: str) -> list[int]:
    """The random_urdfs model ids of a split."""
    _check_split(split)
    return list(_splits()["objects"][split])


def marker_looks(split: str) -> list[dict[str, str]]:
    """The marker looks (colour, accent, pattern) of a split."""
    _check_split(split)
    return list(_splits()["markers"][split])


def _check_split(split: str) -> None:
    if split not in SPLITS:
        raise ValueError(f"unknown object split {split!r}; splits are {', '.join(SPLITS)}")


class NoRoom(RuntimeError):
    """A random layout left no free spot for an item; the caller may draw another."""


@dataclass(frozen=True)
class Start:
    """A start state: which action it is for, and the items a success may involve.

    Attributes:
        name: the skill row (``grasp-from-desk/clutter``) or task (``rearrange``).
        action: the PDDL action, for skill starts.
        targets: items the skill may act on (any one of them, for a clutter grasp).

    """

    name: str
    action: str | None
    targets: tuple[str, ...] = ()


class Placer:
    """Puts items on the desk, in drawers, in the cabinet or in the gripper, without overlap."""

    def __init__(self, scene: DeskScene, rng: np.random.Generator, split: str) -> None:
        self.scene, self.rng, self.split = scene, rng, split
        self.models = object_models(split)
        self.looks = marker_looks(split)
        self.taken: dict[str, list[np.ndarray]] = {}

    def _spot(self, where: str, sample: Callable[[], np.ndarray]) -> np.ndarray:
        taken = self.taken.setdefault(where, [])
        for _ in range(2000):
            xy = sample()
            if all(np.linalg.norm(xy - t) >= MIN_GAP[where] for t in taken):
                taken.append(xy)
                return xy
        raise NoRoom(f"no free spot left in {where}")

    def new_item(self, name: str, pos: Sequence[float] | np.ndarray, yaw: float, kind: str | None = None) -> str:
        """Add an item at ``pos``; ``kind`` is ``marker`` or ``object`` (default: from the name)."""
        if (kind or ("marker" if name.startswith("marker") else "object")) == "marker":
            look = self.looks[int(self.rng.integers(len(self.looks)))]
            orn = p.getQuaternionFromEuler((np.pi / 2, 0, yaw))  # lying down
            self.scene.add_marker(name, look, pos, orn)
        else:
            model = self.models[int(self.rng.integers(len(self.models)))]
            item = self.scene.add_object(name, model, pos, yaw)
            self._center(item.body, model, pos)
        return name

    def _center(self, body: int, model: int, pos: Sequence[float] | np.ndarray) -> None:
        """Shift an object so the middle of its shape, not its mesh origin, is at ``pos`` (x, y)."""
        from sim import assets

        origin, orn = self.scene.pose(body)
        rot = np.array(p.getMatrixFromQuaternion(orn.tolist())).reshape(3, 3)
        world = assets.object_vertices(model, self.scene.cfg.items.max_extent) @ rot.T + origin
        middle = (world.min(0) + world.max(0)) / 2
        shifted = origin + np.array([pos[0] - middle[0], pos[1] - middle[1], 0.0])
        p.resetBasePositionAndOrientation(body, shifted.tolist(), orn.tolist(), physicsClientId=self.scene.client)

    def on_desk(self, name: str, kind: str | None = None) -> str:
        r = self.scene.cfg.desk.region
        xy = self._spot("desk", lambda: self.rng.uniform(r.low, r.high))
        return self.new_item(name, (xy[0], xy[1], 0.035), self.rng.uniform(-np.pi, np.pi), kind=kind)

    def in_drawer(self, name: str, drawer: str, kind: str | None = None) -> str:
        dr = self.scene.cfg.chest.drawer
        # Not against the walls or in the corners, where the fingers cannot reach around an item.
        margin_x, margin_y = 0.06, 0.065
        y_hi = dr.inner_half_width - margin_y
        y_lo = -y_hi
        hpos, _ = self.scene.pose(self.scene.holder)
        if drawer == "left-drawer" and hpos[2] > self.scene.cfg.floor_z + 0.1:  # keep clear of the holder
            hy = self.scene.cfg.holder.drawer_xy[1]
            y_hi = min(y_hi, hy - self.scene.cfg.holder.outer_half - 0.032)
        x_hi = dr.travel - 0.07  # the part that comes out of the chest, clear of its front
        local = self._spot(drawer, lambda: self.rng.uniform((margin_x, y_lo), (x_hi, y_hi)))
        pos = self.scene.drawer_point(drawer, (local[0], local[1], dr.bottom_z + 0.03))
        is_marker = (kind or ("marker" if name.startswith("marker") else "object")) == "marker"
        # A 10 cm marker lies along the drawer (its axis within 23° of the drawer's depth).
        yaw = np.pi / 2 + self.rng.uniform(-0.4, 0.4) if is_marker else self.rng.uniform(-np.pi, np.pi)
        return self.new_item(name, pos, yaw, kind=kind)

    def in_cabinet(self, name: str, kind: str | None = None) -> str:
        cab = self.scene.cfg.cabinet
        half = np.array(cab.half_size) - cab.wall - 0.04
        xy = self._spot("cabinet", lambda: np.array(cab.center) + self.rng.uniform(-half, half))
        return self.new_item(name, (xy[0], xy[1], 0.035), self.rng.uniform(-np.pi, np.pi), kind=kind)

    def in_holder(self, name: str) -> str:
        """A marker standing in the holder."""
        look = self.looks[int(self.rng.integers(len(self.looks)))]
        hpos, _ = self.scene.pose(self.scene.holder)
        pos = hpos + np.array([0.0, 0.0, self.scene.cfg.marker.length / 2 + 0.01])
        self.scene.add_marker(name, look, pos, (0, 0, 0, 1))
        return name

    def in_gripper(self, name: str, vertical: bool = False, kind: str | None = None) -> str:
        """An item held between the fingers at the arm's home pose (markers at their upper end)."""
        scene = self.scene
        ee, _ = scene.ee_pose()
        if (kind or ("marker" if name.startswith("marker") else "object")) == "marker":
            look = self.looks[int(self.rng.integers(len(self.looks)))]
            if vertical:
                pos = ee - np.array([0, 0, scene.cfg.marker.length / 2 - 0.02])
                orn = (0, 0, 0, 1)
            else:
                pos, orn = ee, p.getQuaternionFromEuler((0, np.pi / 2, 0))  # axis along x, across the fingers
            scene.add_marker(name, look, pos, orn)
        else:
            model = self.models[int(self.rng.integers(len(self.models)))]
            scene.add_object(name, model, ee, self.rng.uniform(-np.pi, np.pi))
        scene.hold(name)
        return name


def settle(scene: DeskScene, substeps: int = SETTLE_SUBSTEPS) -> None:
    """Let dropped items come to rest, the arm holding its pose."""
    for _ in range(substeps):
        p.stepSimulation(physicsClientId=scene.client)


# -- skill starts ------------------------------------------------------------------------------

SKILL_ROWS: tuple[str, ...] = (
    "insert-marker",
    "grasp-from-left-drawer/single",
    "grasp-from-left-drawer/clutter",
    "grasp-from-right-drawer/single",
    "grasp-from-right-drawer/clutter",
    "grasp-from-desk/single",
    "grasp-from-desk/clutter",
    "open-right-drawer",
    "open-left-drawer",
    "open-cabinet",
    "place-on-desk",
    "place-in-cabinet",
    "place-in-left-drawer",
    "place-in-right-drawer",
    "close-right-drawer",
    "close-left-drawer",
    "close-cabinet",
)
"""The rows of the paper's Table 1: one per skill, two (single, clutter) for each grasp."""


def sample_skill(
    scene: DeskScene, row: str, rng: np.random.Generator, split: str = "train", items: int | None = None
) -> Start:
    """Set the scene to a start of one skill row, as the paper's skill descriptions say.

    ``items`` (grasp rows only) puts up to that many objects at the site instead of the row's one
    or three, as many as fit: the paper's training reset for the grasps, "a clutter of many
    training objects" thrown onto the desk or into the drawer. A layout that leaves no room for
    an item is drawn again from the same generator (at most ten times), so every seed gives a start.
    """
    if row not in SKILL_ROWS:
        from ember_tamp.errors import closest

        hint = closest(row, SKILL_ROWS)
        raise ValueError(f"unknown skill row {row!r}" + (f" (did you mean {hint!r}?)" if hint else ""))
    for _ in range(9):
        try:
            return _sample_skill(scene, row, rng, split, items)
        except NoRoom:
            continue
    return _sample_skill(scene, row, rng, split, items)


def _sample_skill(scene: DeskScene, row: str, rng: np.random.Generator, split: str, items: int | None) -> Start:
    action, _, variant = row.partition("/")
    scene.reset_world()
    place = Placer(scene, rng, split)
    n = 3 if variant == "clutter" else 1
    targets: tuple[str, ...] = ()
    if action.startswith("grasp-from-"):
        where = action.removeprefix("grasp-from-")
        if where in DRAWERS:
            scene.set_location(where, scene.cfg.chest.drawer.travel)
            if where == "left-drawer":
                scene.park_holder()  # as on the paper's desk: nothing is graspable beside the holder
        placed: list[str] = []
        for i in range(1, max(n, items or 0) + 1):
            try:
                name = f"object{i}"
                placed.append(place.in_drawer(name, where) if where in DRAWERS else place.on_desk(name))
            except NoRoom:
                if i <= n:
                    raise
                break  # a crowd: as many as fit
        targets = tuple(placed)
    elif action.startswith("place-"):
        where = action.removeprefix("place-").removeprefix("on-").removeprefix("in-")
        if where in DRAWERS:
            scene.set_location(where, scene.cfg.chest.drawer.travel)
        elif where == "cabinet":
            scene.set_location("cabinet", scene.cfg.cabinet.door.max_angle)
        targets = (place.in_gripper("object1"),)
    elif action.startswith("open-"):
        pass  # everything starts closed
    elif action.startswith("close-"):
        where = action.removeprefix("close-")
        q = scene.cfg.cabinet.door.max_angle if where == "cabinet" else scene.cfg.chest.drawer.travel
        scene.set_location(where, q)
    elif action == "insert-marker":
        scene.set_location("left-drawer", scene.cfg.chest.drawer.travel)
        scene.place_holder()
        targets = (place.in_gripper("marker1", vertical=True),)
    settle(scene)
    return Start(row, action, targets)


# -- task starts -------------------------------------------------------------------------------

TASKS = ("organize-desk", "organize-markers", "rearrange")


def sample_init(
    scene: DeskScene,
    init: frozenset[str],
    types: dict[str, str],
    rng: np.random.Generator,
    split: str = "test",
    name: str = "problem",
) -> Start:
    """Set the scene to a start in which exactly the atoms of a problem's ``:init`` hold.

    A layout that leaves no room for an item is drawn again, as in ``sample_skill``.

    Args:
        scene: the scene to set.
        init: true atoms such as ``(at object1 desk)``, ``(opened left-drawer)``, ``(in marker1 robot)``.
        types: each object's type (``marker`` items become markers, other items objects).
        rng: where positions, orientations and models come from.
        split: the object split.
        name: what the start is called.

    """
    for _ in range(9):
        try:
            return _sample_init(scene, init, types, rng, split, name)
        except NoRoom:
            continue
    return _sample_init(scene, init, types, rng, split, name)


def _sample_init(
    scene: DeskScene, init: frozenset[str], types: dict[str, str], rng: np.random.Generator, split: str, name: str
) -> Start:
    scene.reset_world()
    place = Placer(scene, rng, split)
    for atom in sorted(init):
        words = atom.strip("()").split()
        if words[0] == "opened":
            q = scene.cfg.cabinet.door.max_angle if words[1] == "cabinet" else scene.cfg.chest.drawer.travel
            scene.set_location(words[1], q)
    items: list[str] = []
    for atom in sorted(init):
        words = atom.strip("()").split()
        if words[0] == "at":
            item, loc = words[1], words[2]
            kind = "marker" if types.get(item) == "marker" else "object"
            if loc == "desk":
                items.append(place.on_desk(item, kind))
            elif loc == "cabinet":
                items.append(place.in_cabinet(item, kind))
            else:
                items.append(place.in_drawer(item, loc, kind))
        elif words[0] == "inserted":
            items.append(place.in_holder(words[1]))
    for atom in sorted(init):
        words = atom.strip("()").split()
        if words[0] == "in":
            settle(scene)
            items.append(place.in_gripper(words[1], kind="marker" if types.get(words[1]) == "marker" else "object"))
    settle(scene)
    return Start(name, None, tuple(items))


def sample_task(scene: DeskScene, task: str, rng: np.random.Generator, split: str = "test") -> Start:
    """Set the scene to a start of one of the paper's tasks: the ``:init`` of ``goals/<task>.pddl``."""
    if task not in TASKS:
        from ember_tamp.errors import closest

        hint = closest(task, TASKS)
        raise ValueError(f"unknown task {task!r}" + (f" (did you mean {hint!r}?)" if hint else ""))
    from ember_tamp import paths
    from ember_tamp.planning.domain import load_domain
    from ember_tamp.planning.lint import load_problem

    problem = load_problem(paths.GOALS / f"{task}.pddl", load_domain(paths.DOMAIN))
    types = {o: t for o, t in problem.objects.items() if t in ("item", "marker")}
    return sample_init(scene, problem.init, types, rng, split, name=task)
