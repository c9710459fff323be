"""The true symbolic state of the scene, read from the simulator's privileged state.

This is the judge, not a sense: evaluations use it to decide success, and the example-image
generator uses it to pick states in which a stage's condition holds. Learned components never
read it; they see camera images only (a test runs a learned episode with this made to raise).

Atoms are written exactly as the planner and the grounding registry write them, e.g.
``(opened left-drawer)``, ``(at object1 desk)``, ``(in marker2 robot)``, ``(grasped robot)``,
``(inserted marker1)``.
"""

from __future__ import annotations

import numpy as np
import pybullet as p

from sim.scene import DeskScene

ROBOT = "robot"
LOCATIONS = ("desk", "left-drawer", "right-drawer", "cabinet")
#: Below this height an item has fallen off the desk.
FLOOR_Z = -0.05


def opened(scene: DeskScene, location: str) -> bool:
    """A drawer pulled out past ``opened_above`` metres, or the door lifted past its angle."""
    q = scene.location_q(location)
    limit = scene.cfg.cabinet.door.opened_above if location == "cabinet" else scene.cfg.chest.drawer.opened_above
    return q > limit


def shut(scene: DeskScene, location: str) -> bool:
    """A drawer pushed all the way in, or the door down on the cabinet."""
    q = scene.location_q(location)
    limit = scene.cfg.cabinet.door.shut_below if location == "cabinet" else scene.cfg.chest.drawer.shut_below
    return q < limit


def ajar(scene: DeskScene) -> list[str]:
    """Locations neither open nor shut.

    Closed-world atoms read these as not opened; a judge that requires a location closed must
    also require it not ajar.
    """
    return [
        loc for loc in ("left-drawer", "right-drawer", "cabinet") if not opened(scene, loc) and not shut(scene, loc)
    ]


def location_of(scene: DeskScene, item: str) -> str | None:
    """Where an item rests: one of LOCATIONS, or None (held, inserted, fallen, or in between)."""
    if scene.grasp is not None and scene.grasp.item == item:
        return None
    body = scene.items[item].body
    pos, _ = scene.pose(body)
    cfg = scene.cfg
    dr = cfg.chest.drawer
    for drawer in dr.centers_y:
        dpos, dorn = scene.link_pose(drawer)
        inv = p.invertTransform(dpos.tolist(), dorn.tolist())
        local, _ = p.multiplyTransforms(inv[0], inv[1], pos.tolist(), (0, 0, 0, 1))
        if (
            0.0 <= local[0] <= dr.inner_depth
            and abs(local[1]) <= dr.inner_half_width
            and dr.bottom_z - 0.01 <= local[2] <= dr.bottom_z + dr.inner_height
        ):
            return drawer
    (kx, ky), (hx, hy) = cfg.cabinet.center, cfg.cabinet.half_size
    if (
        abs(pos[0] - kx) <= hx - cfg.cabinet.wall
        and abs(pos[1] - ky) <= hy - cfg.cabinet.wall
        and 0 <= pos[2] <= cfg.cabinet.height
    ):
        return "cabinet"
    d = cfg.desk
    on_top = 0.0 <= pos[2] <= 0.12
    within = abs(pos[0] - d.center[0]) <= d.half_extents[0] and abs(pos[1] - d.center[1]) <= d.half_extents[1]
    under_chest = pos[0] >= cfg.chest.front_x and abs(pos[1]) <= cfg.chest.half_width
    if on_top and within and not under_chest:
        return "desk"
    return None


def inserted(scene: DeskScene, item: str) -> bool:
    """A marker stands in the holder: its axis near vertical and its lower end inside the cup."""
    it = scene.items[item]
    if it.kind != "marker" or (scene.grasp is not None and scene.grasp.item == item):
        return False
    pos, orn = scene.pose(it.body)
    axis = np.array(p.getMatrixFromQuaternion(orn.tolist())).reshape(3, 3)[:, 2]
    if abs(axis[2]) < np.cos(np.radians(30)):
        return False
    hpos, horn = scene.pose(scene.holder)
    inv = p.invertTransform(hpos.tolist(), horn.tolist())
    local, _ = p.multiplyTransforms(inv[0], inv[1], pos.tolist(), (0, 0, 0, 1))
    h = scene.cfg.holder
    bottom = local[2] - abs(axis[2]) * scene.cfg.marker.length / 2
    return bool(abs(local[0]) <= h.inner_half and abs(local[1]) <= h.inner_half and bottom <= h.height * 0.8)


def fallen(scene: DeskScene, item: str) -> bool:
    """The item left the desk (below it, or beyond its edges)."""
    pos, _ = scene.pose(scene.items[item].body)
    return bool(pos[2] < FLOOR_Z)


def ground_truth(scene: DeskScene) -> frozenset[str]:
    """Every true atom of domain/ember.pddl in the scene, closed-world."""
    atoms: set[str] = {f"(opened {loc})" for loc in ("left-drawer", "right-drawer", "cabinet") if opened(scene, loc)}
    if scene.grasp is not None and scene.grasp.item is not None:
        atoms.add(f"(grasped {ROBOT})")
        atoms.add(f"(in {scene.grasp.item} {ROBOT})")
    for name, item in scene.items.items():
        if item.kind == "marker" and inserted(scene, name):
            atoms.add(f"(inserted {name})")
            continue
        loc = location_of(scene, name)
        if loc is not None:
            atoms.add(f"(at {name} {loc})")
    return frozenset(atoms)
