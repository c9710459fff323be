"""Oracle controllers for the 14 skills, and the scripted marker re-orientation.

The oracles read the simulator's privileged state (poses, joint positions) and act only through
the paper's 5-D action, like any other executor. They exist to prove the scene (every skill can
be done through that action space, every predicate flips) and as the ``oracle`` reference row in
evaluations. They never produce training data for a learned skill, and are never one.

A controller is a generator of actions: it reads the scene when it is resumed, so it reacts to
what happened since its last action. :func:`run` drives one for at most a step budget.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator

import numpy as np
import pybullet as p

from sim import assets, truth
from sim.scene import DeskScene

Controller = Iterator[np.ndarray]
OPEN, CLOSE = 0.0, 1.0
SAFE_Z = 0.24  # above the drawers' walls, the chest and the cabinet's walls
#: Steps a place waits with the hand open and still after its release before it moves away, and
#: the arm's return too when a skill was stopped with its fingers still opening (``arm_reset``).
RELEASE_WAIT = 4


def _action(scene: DeskScene, target: np.ndarray, yaw: float, grip: float) -> np.ndarray:
    r = scene.cfg.robot
    delta = np.clip((target - scene.target_pos) * 100.0, -r.max_translation_cm, r.max_translation_cm)
    dyaw = float(np.clip(yaw - scene.target_yaw, -r.max_rotation, r.max_rotation))
    return np.array([*delta, dyaw, grip])


def go(
    scene: DeskScene,
    target: np.ndarray | tuple[float, ...],
    yaw: float,
    grip: float,
    tol: float = 0.01,
    max_steps: int = 30,
    speed_cm: float | None = None,
) -> Controller:
    """Move the end-effector to ``target`` (and ``yaw``), holding the gripper command.

    Ends when the hand is there, or when it has stopped moving short of it (blocked).
    """
    target = np.asarray(target, dtype=float)
    last = None
    still = 0
    for _ in range(max_steps):
        a = _action(scene, target, yaw, grip)
        if speed_cm is not None:
            a[:3] = np.clip(a[:3], -speed_cm, speed_cm)
        yield a
        ee, _ = scene.ee_pose()
        commanded = np.allclose(scene.target_pos, np.clip(target, *_ws(scene)), atol=1e-4)
        if commanded and abs(scene.target_yaw - yaw) < 1e-3:
            if np.linalg.norm(ee - scene.target_pos) < tol:
                return
            still = still + 1 if last is not None and np.linalg.norm(ee - last) < 0.0015 else 0
            if still >= 3:
                return
        last = ee


def _ws(scene: DeskScene) -> tuple[np.ndarray, np.ndarray]:
    w = scene.cfg.robot.workspace
    return np.array(w.low), np.array(w.high)


def wait(scene: DeskScene, n: int, grip: float) -> Controller:
    for _ in range(n):
        yield np.array([0.0, 0.0, 0.0, 0.0, grip])


def _above(xyz: np.ndarray, z: float) -> np.ndarray:
    return np.array([xyz[0], xyz[1], z])


def _shape(scene: DeskScene, name: str) -> np.ndarray:
    """The item's surface points in the world frame (mesh vertices, or a marker's ends)."""
    item = scene.items[name]
    pos, orn = scene.pose(item.body)
    rot = np.array(p.getMatrixFromQuaternion(orn.tolist())).reshape(3, 3)
    if item.model is not None:
        local = assets.object_vertices(item.model, scene.cfg.items.max_extent)
    else:
        m = scene.cfg.marker
        ang = np.linspace(0, 2 * np.pi, 8, endpoint=False)
        ring = np.stack([m.radius * np.cos(ang), m.radius * np.sin(ang), np.zeros_like(ang)], 1)
        half = np.array([0.0, 0.0, m.length / 2])
        local = np.concatenate([ring + half, ring - half])
    world: np.ndarray = local @ rot.T + pos
    return world


HAND_HALF = (0.035, 0.105)  # the hand's footprint: half its thickness, half its length (finger axis)


def _keep_out(scene: DeskScene, location: str) -> list[tuple[np.ndarray, np.ndarray]]:
    """Boxes (x-y) the hand must not cover when it reaches down to grasp at ``location``."""
    cfg = scene.cfg
    ch, dr, h = cfg.chest, cfg.chest.drawer, cfg.handle
    boxes = [(np.array([ch.front_x, -ch.half_width]), np.array([ch.front_x + ch.depth, ch.half_width]))]
    for drawer, y in dr.centers_y.items():
        panel = ch.front_x - scene.location_q(drawer)
        half = dr.inner_half_width + ch.wall
        if drawer == location:  # reaching into it: only its tall front panel and knob are in the way
            boxes.append((np.array([panel - ch.wall - h.knob_standoff - 0.01, y - half]), np.array([panel, y + half])))
        else:
            front = panel - ch.wall - h.knob_standoff - h.radius - 0.01
            boxes.append((np.array([front, y - half]), np.array([ch.front_x, y + half])))
    (kx, ky), (hx, hy) = cfg.cabinet.center, cfg.cabinet.half_size
    boxes.append((np.array([kx - hx, ky - hy]), np.array([kx + hx, ky + hy])))
    return boxes


def _footprint_clear(center: np.ndarray, yaw: float, boxes: list[tuple[np.ndarray, np.ndarray]]) -> float:
    """How far (m) the hand's footprint stays from the nearest keep-out box (negative: overlap)."""
    along, across = np.array([np.cos(yaw), np.sin(yaw)]), np.array([-np.sin(yaw), np.cos(yaw)])
    corners = [center + sa * HAND_HALF[0] * along + sb * HAND_HALF[1] * across for sa in (-1, 1) for sb in (-1, 1)]
    pts = np.array(corners + [center + t * across * HAND_HALF[1] for t in np.linspace(-1, 1, 5)])
    gap = np.inf
    for lo, hi in boxes:
        outside = np.maximum(np.maximum(lo - pts, pts - hi), 0.0)
        d = np.linalg.norm(outside, axis=1)
        inside = np.all((pts >= lo) & (pts <= hi), axis=1)
        gap = min(gap, float(np.min(np.where(inside, -1.0, d))))
    return gap


def _drawer_walls(scene: DeskScene, drawer: str) -> np.ndarray:
    """Points along a drawer's inner side walls, where no finger may come down."""
    dr = scene.cfg.chest.drawer
    xs = np.linspace(0.0, dr.inner_depth, 20)
    return np.array([scene.drawer_point(drawer, (x, s * dr.inner_half_width, 0.03)) for x in xs for s in (-1, 1)])


def _pinch(
    points: np.ndarray,
    yaws: np.ndarray,
    keep_out: list[tuple[np.ndarray, np.ndarray]],
    obstacles: np.ndarray | None,
    reach: Callable[[np.ndarray], bool],
) -> tuple[tuple[int, int, float], float, np.ndarray]:
    """The best pinch of ``points``: (score, yaw, centre); a lower score is better.

    The score ranks, in order: the hand's footprint clear of the ``keep_out`` boxes (by 1 cm) and
    the centre within ``reach``; how many fingers would come down on an obstacle (a neighbouring
    item, a drawer wall); how wide the pinch is.
    """
    best = None
    for yaw in yaws:
        across = np.array([-np.sin(yaw), np.cos(yaw)])  # the fingers close along the hand's y axis
        along = np.array([np.cos(yaw), np.sin(yaw)])
        a, b = points[:, :2] @ across, points[:, :2] @ along
        width = float(a.max() - a.min())
        mid = across * (a.max() + a.min()) / 2 + along * (b.max() + b.min()) / 2
        blocked = int(_footprint_clear(mid, float(yaw), keep_out) < 0.01 or not reach(mid))
        crowded = 0
        if obstacles is not None and len(obstacles):
            for side in (-1, 1):
                finger = mid + side * across * (0.04 + 0.005)
                crowded += int(np.min(np.linalg.norm(obstacles[:, :2] - finger, axis=1)) < 0.018)
        key = (blocked, crowded, round(width, 4))
        if best is None or key < best[0]:
            best = (key, float(yaw), mid)
    assert best is not None
    return best


# -- grasp ------------------------------------------------------------------------------------


def grasp(scene: DeskScene, location: str, targets: tuple[str, ...] = (), attempts: int = 3) -> Controller:
    """Pick up one item resting at ``location`` (one of ``targets``, if any are still there).

    In clutter, each candidate item is scored by its best pinch (see :func:`_pinch`) and the
    easiest is taken: any one counts, as in the paper's clutter rows. A pinch that closes on
    nothing is lifted clear and tried again, preferring an item not tried yet.
    """
    tried: list[str] = []
    for _ in range(attempts):
        names = [t for t in targets if truth.location_of(scene, t) == location] or [
            n for n in scene.items if truth.location_of(scene, n) == location
        ]
        if not names:
            return
        name, yaw, mid = _plan_grasp(scene, location, names, tried)
        tried.append(name)
        points = _shape(scene, name)
        low, high = points[:, 2].min(), points[:, 2].max()
        grasp_z = max(low + min(0.016, (high - low) / 2), low + 0.008)
        center = np.array([mid[0], mid[1], grasp_z])
        yield from go(scene, _above(center, SAFE_Z), yaw, OPEN)
        yield from go(scene, _above(center, high + 0.05), yaw, OPEN, tol=0.006)
        yield from go(scene, center, yaw, OPEN, tol=0.004, speed_cm=2.0)
        for a in wait(scene, 6, CLOSE):
            yield a
            if scene.grasp is not None:
                break
        if scene.grasp is not None:
            yield from wait(scene, 2, CLOSE)
            yield from go(scene, _above(scene.target_pos, SAFE_Z), yaw, CLOSE, tol=0.03)
            return
        yield from go(scene, _above(scene.target_pos, high + 0.06), yaw, OPEN, tol=0.02)


def _plan_grasp(scene: DeskScene, location: str, names: list[str], tried: list[str]) -> tuple[str, float, np.ndarray]:
    """Which item to pinch, at which yaw and centre (items tried before rank last)."""
    cfg = scene.cfg
    in_drawer = location in cfg.chest.drawer.centers_y
    keep_out = _keep_out(scene, location)
    walls = _drawer_walls(scene, location) if in_drawer else np.zeros((0, 3))
    # In a drawer the hand's long side lies across it (along y), clear of the front panel.
    yaws = np.linspace(-0.6, 0.6, 13) if in_drawer else np.linspace(-np.pi / 2, np.pi / 2, 25)

    def reach(mid: np.ndarray) -> bool:
        # Deep under the chest's front the wrist meets it; far left, the elbow meets the cabinet.
        return bool(mid[0] < cfg.chest.front_x - 0.07 and (not in_drawer or mid[1] < 0.21))

    plans = []
    for name in names:
        neighbours = [_shape(scene, o) for o in scene.items if o != name]
        obstacles = np.concatenate([*neighbours, walls]) if neighbours or len(walls) else None
        score, yaw, mid = _pinch(_shape(scene, name), yaws, keep_out, obstacles, reach)
        plans.append(((tried.count(name), *score), name, yaw, mid))
    _, name, yaw, mid = min(plans, key=lambda plan: plan[0])
    return name, yaw, mid


# -- place ------------------------------------------------------------------------------------


def _free_spot(scene: DeskScene, location: str, held: str) -> np.ndarray:
    cfg = scene.cfg
    others = [scene.pose(i.body)[0][:2] for n, i in scene.items.items() if n != held]
    if location == "desk":
        r = cfg.desk.region
        grid = [
            np.array([x, y])
            for x in np.linspace(r.low[0] + 0.03, r.high[0] - 0.03, 5)
            for y in np.linspace(r.low[1] + 0.03, r.high[1] - 0.03, 7)
        ]
        z = 0.0
    elif location == "cabinet":
        kx, ky = cfg.cabinet.center
        grid = [np.array([kx + dx, ky + dy]) for dx in (-0.06, 0.0, 0.06) for dy in (-0.05, 0.0, 0.05)]
        z = 0.0
    else:
        dr = cfg.chest.drawer
        ys = (-0.07, -0.03) if location == "left-drawer" else (-0.06, 0.0, 0.06)
        grid = [np.array(scene.drawer_point(location, (x, y, 0))[:2]) for x in (0.05, 0.10) for y in ys]
        z = dr.bottom_z
    best = max(grid, key=lambda g: min((float(np.linalg.norm(g - o)) for o in others), default=1.0))
    return np.array([best[0], best[1], z])


def place(scene: DeskScene, location: str, targets: tuple[str, ...] = ()) -> Controller:
    """Put the held item down at ``location``."""
    if scene.grasp is None or scene.grasp.item is None:
        return
    held = scene.grasp.item
    spot = _free_spot(scene, location, held)
    lo, _ = scene.aabb(scene.items[held].body)
    ee, _ = scene.ee_pose()
    below = ee[2] - lo[2]  # how far the item hangs below the fingertips
    release_z = spot[2] + below + 0.015
    yaw = scene.target_yaw
    yield from go(scene, _above(scene.target_pos, SAFE_Z), yaw, CLOSE, tol=0.03)
    yield from go(scene, _above(spot, SAFE_Z), yaw, CLOSE, tol=0.02)
    yield from go(scene, _above(spot, release_z), yaw, CLOSE, tol=0.006, speed_cm=2.5)
    yield from wait(scene, RELEASE_WAIT, OPEN)
    yield from go(scene, _above(spot, SAFE_Z), yaw, OPEN, tol=0.03)


# -- drawers ------------------------------------------------------------------------------------


def _handle(scene: DeskScene, drawer: str) -> np.ndarray:
    c, h = scene.cfg.chest, scene.cfg.handle
    return np.array(scene.drawer_point(drawer, (-c.wall - h.knob_standoff, 0.0, h.knob_height)))


def open_drawer(scene: DeskScene, drawer: str, pull_cm: float = 2.5) -> Controller:
    """Grasp the drawer's knob from above and pull it out, at most ``pull_cm`` per step."""
    handle = _handle(scene, drawer)
    yaw = 0.0  # the hand's long side along the chest
    yield from go(scene, _above(handle, SAFE_Z), yaw, OPEN)
    yield from go(scene, _above(handle, handle[2] + 0.05), yaw, OPEN, tol=0.006)
    yield from go(scene, handle, yaw, OPEN, tol=0.004, speed_cm=2.0)
    for a in wait(scene, 6, CLOSE):
        yield a
        if scene.grasp is not None:
            break
    pulled = handle - np.array([scene.cfg.chest.drawer.travel, 0, 0])
    yield from go(scene, pulled, yaw, CLOSE, tol=0.01, speed_cm=pull_cm)
    yield from wait(scene, 2, OPEN)
    yield from go(scene, _above(scene.target_pos, SAFE_Z), yaw, OPEN, tol=0.03)


def close_drawer(scene: DeskScene, drawer: str) -> Controller:
    """Push the drawer in by its handle, fingers closed."""
    handle = _handle(scene, drawer)
    start = handle - np.array([0.03, 0, 0.0])
    yield from go(scene, _above(start, SAFE_Z), 0.0, CLOSE)
    yield from go(scene, start, 0.0, CLOSE, tol=0.006)
    closed = _handle_closed(scene, drawer) + np.array([0.0, 0, 0])
    yield from go(scene, closed - np.array([0.012, 0, 0]), 0.0, CLOSE, tol=0.01, speed_cm=3.0)
    yield from go(scene, scene.target_pos - np.array([0.05, 0, 0]), 0.0, CLOSE, tol=0.02)
    yield from go(scene, _above(scene.target_pos, SAFE_Z), 0.0, OPEN, tol=0.03)


def _handle_closed(scene: DeskScene, drawer: str) -> np.ndarray:
    c, h = scene.cfg.chest, scene.cfg.handle
    return np.array([c.front_x - c.wall - h.knob_standoff, c.drawer.centers_y[drawer], h.knob_height])


# -- cabinet ----------------------------------------------------------------------------------


def _door_handle(scene: DeskScene, angle: float) -> np.ndarray:
    """Where the door's handle bar is when the door stands at ``angle``."""
    cab, h = scene.cfg.cabinet, scene.cfg.handle
    (kx, ky), (_, hy) = cab.center, cab.half_size
    y, z = -2 * hy - h.standoff, cab.wall / 2
    return np.array(
        [kx, ky + hy + y * np.cos(angle) + z * np.sin(angle), cab.height - y * np.sin(angle) + z * np.cos(angle)]
    )


def handle_point(scene: DeskScene, location: str) -> np.ndarray:
    """Where the gripper holds a location's handle now (privileged)."""
    if location == "cabinet":
        return _door_handle(scene, scene.location_q("cabinet"))
    return _handle(scene, location)


def _turn(scene: DeskScene, start: float, end: float, steps: int) -> Controller:
    for angle in np.linspace(start, end, steps)[1:]:
        yield from go(scene, _door_handle(scene, float(angle)), 0.0, CLOSE, tol=0.02, max_steps=4)


def open_cabinet(scene: DeskScene) -> Controller:
    """Grasp the door's handle and lift it along its arc until it falls open past vertical."""
    handle = _door_handle(scene, scene.location_q("cabinet"))
    yield from go(scene, _above(handle, SAFE_Z + 0.06), 0.0, OPEN)
    yield from go(scene, _above(handle, handle[2] + 0.05), 0.0, OPEN, tol=0.006)
    yield from go(scene, handle, 0.0, OPEN, tol=0.004, speed_cm=2.0)
    for a in wait(scene, 6, CLOSE):
        yield a
        if scene.grasp is not None:
            break
    yield from _turn(scene, scene.location_q("cabinet"), 1.70, 12)
    yield from wait(scene, 3, OPEN)
    # Up off the bar before anything else: drawn back towards the robot, the open fingers hook
    # the bar and pull the door shut again.
    yield from go(scene, _above(scene.target_pos, scene.target_pos[2] + 0.08), 0.0, OPEN, tol=0.03)


def close_cabinet(scene: DeskScene) -> Controller:
    """Grasp the open door's handle (on top of it now) and lower it along its arc."""
    angle = scene.location_q("cabinet")
    handle = _door_handle(scene, angle)
    yield from go(scene, handle + np.array([0, 0, 0.06]), 0.0, OPEN)
    yield from go(scene, handle, 0.0, OPEN, tol=0.004, speed_cm=2.0)
    for a in wait(scene, 6, CLOSE):
        yield a
        if scene.grasp is not None:
            break
    yield from _turn(scene, angle, 0.0, 12)
    yield from wait(scene, 3, OPEN)
    yield from go(scene, _above(scene.target_pos, SAFE_Z + 0.06), 0.0, OPEN, tol=0.03)


# -- marker -----------------------------------------------------------------------------------


def insert_marker(
    scene: DeskScene, targets: tuple[str, ...] = (), miss: tuple[float, float] = (0.0, 0.0)
) -> Controller:
    """Lower the vertical marker in the gripper into the holder and let go.

    ``miss`` aims the marker's tip that far (x, y metres) off the cup's centre: an insertion that
    fails, the marker let go beside the holder or on its rim (the grounding heads' chains).
    """
    if scene.grasp is None or scene.grasp.item is None:
        return
    marker = scene.items[scene.grasp.item]
    hpos, _ = scene.pose(scene.holder)
    ends = _shape(scene, marker.name)
    tip = ends[np.argmin(ends[:, 2])]  # the lower end of the marker
    ee, _ = scene.ee_pose()
    below = ee[2] - tip[2]
    offset = np.array([ee[0] - tip[0], ee[1] - tip[1], 0.0])  # aim the tip, not the hand, at the cup
    aim = hpos + offset + np.array([*miss, 0.0])
    yaw = scene.target_yaw
    floor = hpos[2] + 0.008
    yield from go(scene, _above(aim, max(SAFE_Z, floor + below + 0.08)), yaw, CLOSE, tol=0.01)
    yield from go(scene, _above(aim, floor + below + 0.06), yaw, CLOSE, tol=0.004, speed_cm=2.0)
    yield from go(scene, _above(aim, floor + below + 0.012), yaw, CLOSE, tol=0.004, speed_cm=1.5)
    yield from wait(scene, 3, OPEN)
    yield from go(scene, _above(scene.target_pos, SAFE_Z + 0.05), yaw, OPEN, tol=0.03)


def reorient_marker(scene: DeskScene, max_steps: int = 80) -> Controller:
    """The scripted re-orientation before insert-marker: turn the held marker upright.

    The paper's robot pivots the marker against the desk's edge. Here the robot puts the marker
    down, picks it up again near one end, relaxes its grip so the marker swings down about the
    pinch point under gravity, and grips it firmly again once it hangs vertically. Like the
    paper's, this skill is scripted (it reads the marker's pose); it is not learned.
    """
    if scene.grasp is None or scene.grasp.item is None or scene.items[scene.grasp.item].kind != "marker":
        return
    name = scene.grasp.item
    if _upright(scene, name):
        return
    yield from place(scene, "desk")
    pos, orn = scene.pose(scene.items[name].body)
    axis = np.array(p.getMatrixFromQuaternion(orn.tolist())).reshape(3, 3)[:, 2]
    horizontal = axis[:2] / max(np.linalg.norm(axis[:2]), 1e-6)
    end = pos[:2] + horizontal * (scene.cfg.marker.length / 2 - 0.02)
    yaw = float(np.arctan2(horizontal[1], horizontal[0]))
    yaw = (yaw + np.pi / 2) % np.pi - np.pi / 2  # the same pinch, within the wrist's range
    target = np.array([end[0], end[1], max(pos[2], 0.012)])
    yield from go(scene, _above(target, SAFE_Z), yaw, OPEN)
    yield from go(scene, target, yaw, OPEN, tol=0.004, speed_cm=2.0)
    for a in wait(scene, 6, CLOSE):
        yield a
        if scene.grasp is not None:
            break
    if scene.grasp is None:
        return
    yield from go(scene, _above(scene.target_pos, SAFE_Z + 0.06), yaw, CLOSE, tol=0.02)
    scene.loosen()
    body = scene.items[name].body
    p.changeDynamics(body, -1, angularDamping=0.6, physicsClientId=scene.client)
    for _ in range(40):  # let it swing down and settle
        yield np.array([0.0, 0.0, 0.0, 0.0, CLOSE])
        spin = np.linalg.norm(p.getBaseVelocity(body, physicsClientId=scene.client)[1])
        if _upright(scene, name, degrees=4) and spin < 0.3:
            break
    p.changeDynamics(body, -1, angularDamping=0.04, physicsClientId=scene.client)
    scene.tighten()


def _upright(scene: DeskScene, name: str, degrees: float = 15) -> bool:
    _, orn = scene.pose(scene.items[name].body)
    axis = np.array(p.getMatrixFromQuaternion(orn.tolist())).reshape(3, 3)[:, 2]
    return bool(abs(axis[2]) > np.cos(np.radians(degrees)))


def go_home(scene: DeskScene) -> Controller:
    """The arm reset after a skill: up to a safe height, then to the home pose, holding on."""
    grip = scene.gripper
    yield from go(scene, _above(scene.target_pos, max(scene.target_pos[2], SAFE_Z)), scene.target_yaw, grip, tol=0.03)
    yield from go(scene, scene.cfg.robot.home_ee, 0.0, grip, tol=0.01)


def arm_reset(scene: DeskScene) -> Controller:
    """What the executive does after every skill: let go, then ``go_home``.

    A handle, if held, is let go of and left straight upwards once the fingers have opened: drawn
    towards home at once, the opening fingers hook it and drag it back (a cabinet door stopped
    just past vertical falls shut). Fingers just told to open finish opening first: an item let
    go of is still between them, and drawn up at once they carried it home with the hand, a skill
    stopped the frame after its release (docs/journal.md, "A fiftieth session"). A real
    gripper's open command blocks until the fingers are open; this is that wait.
    """
    if scene.grasp is not None and scene.grasp.handle is not None:
        yield from wait(scene, 3, OPEN)
        yield from go(scene, _above(scene.target_pos, scene.target_pos[2] + 0.15), scene.target_yaw, OPEN, tol=0.01)
    elif scene.grasp is None and scene.gripper == OPEN and not fingers_open(scene):
        yield from wait(scene, RELEASE_WAIT, OPEN)
    yield from go_home(scene)


def fingers_open(scene: DeskScene, slack: float = 0.002) -> bool:
    """The fingers are (within ``slack`` metres) as far apart as they open."""
    return scene.finger_gap() >= 2 * scene.cfg.robot.finger_open - slack


# -- registry ---------------------------------------------------------------------------------

ORACLES: dict[str, Callable[[DeskScene, tuple[str, ...]], Controller]] = {
    "grasp-from-desk": lambda s, t: grasp(s, "desk", t),
    "grasp-from-left-drawer": lambda s, t: grasp(s, "left-drawer", t),
    "grasp-from-right-drawer": lambda s, t: grasp(s, "right-drawer", t),
    "place-on-desk": lambda s, t: place(s, "desk", t),
    "place-in-cabinet": lambda s, t: place(s, "cabinet", t),
    "place-in-left-drawer": lambda s, t: place(s, "left-drawer", t),
    "place-in-right-drawer": lambda s, t: place(s, "right-drawer", t),
    "open-left-drawer": lambda s, t: open_drawer(s, "left-drawer"),
    "open-right-drawer": lambda s, t: open_drawer(s, "right-drawer"),
    "open-cabinet": lambda s, t: open_cabinet(s),
    "close-left-drawer": lambda s, t: close_drawer(s, "left-drawer"),
    "close-right-drawer": lambda s, t: close_drawer(s, "right-drawer"),
    "close-cabinet": lambda s, t: close_cabinet(s),
    "insert-marker": lambda s, t: insert_marker(s, t),
}
"""One oracle controller per PDDL action of domain/ember.pddl."""


def run(
    scene: DeskScene,
    controller: Controller,
    max_steps: int = 100,
    on_step: Callable[[np.ndarray], None] | None = None,
    until: Callable[[], bool] | None = None,
) -> int:
    """Step the scene with a controller's actions until it ends, ``max_steps``, or ``until()``; return steps.

    ``until`` is asked before each step (``resets.solve_part``: the skill's last stage holds).
    """
    steps = 0
    for action in controller:
        if steps >= max_steps or (until is not None and until()):
            break
        scene.step(action)
        steps += 1
        if on_step is not None:
            on_step(action)
    return steps


def settle_physics(scene: DeskScene, n: int = 60) -> None:
    for _ in range(n):
        p.stepSimulation(physicsClientId=scene.client)
