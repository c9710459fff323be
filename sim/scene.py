"""The PyBullet desk scene: a Franka Panda at a desk with two drawers, a cabinet and items.

:class:`DeskScene` owns one PyBullet client. It takes the paper's 5-D action (end-effector
translation in centimetres, wrist rotation in radians, gripper 0 open / 1 close), turns it into
joint targets by inverse kinematics, and steps the physics. It renders 64×64 RGB images from the
five cameras. It knows the privileged state (body poses, joint positions, what is held), which
only :mod:`sim.truth`, the samplers and the oracle controllers read; learned components see
:meth:`DeskScene.render` alone.

Grasps are physical: the fingers close by position control against the object. Once both
fingers touch the same item, a fixed constraint holds it (the object is between both fingers
and touching them), so that a held object neither slips nor is teleported; a handle held the
same way is joined by a point-to-point constraint, so the drawer slides and the door turns on
their own joints while the hand pulls.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pybullet as p

from sim import assets
from sim.config import CAMERAS, SceneConfig, load_config

ARM_JOINTS = tuple(range(7))
FINGER_JOINTS = (9, 10)
EE_LINK = 11  # panda_grasptarget: between the fingertips
HAND_LINK = 8
FINGER_FRICTION = 1.5


@dataclass
class Item:
    """An item in the scene: ``object1`` (a random_urdfs model) or ``marker1`` (a cylinder)."""

    name: str
    kind: str  # "object" | "marker"
    body: int
    model: int | None = None
    look: dict[str, str] | None = None


@dataclass
class Grasp:
    """What the gripper holds: an item (fixed constraint) or a handle (point-to-point)."""

    constraint: int
    item: str | None = None
    handle: str | None = None  # "left-drawer" | "right-drawer" | "cabinet"


@dataclass
class Snapshot:
    """Everything :meth:`DeskScene.restore` needs to return to a moment."""

    state_id: int
    target_pos: np.ndarray
    target_yaw: float
    gripper: float
    grasp: tuple[str | None, str | None] | None
    items: tuple[str, ...] = field(default_factory=tuple)


class DeskScene:
    """One PyBullet world with the desk, the robot and the items.

    Args:
        config: the scene (default: ``sim/scene.yaml``).
        gui: open PyBullet's window instead of running headless.
        low_poly: draw the Panda with its collision meshes (7× faster rendering, same shape).
        cameras: which of the five cameras make an observation (default: the config's four).

    """

    def __init__(
        self,
        config: SceneConfig | None = None,
        *,
        gui: bool = False,
        low_poly: bool = True,
        cameras: Sequence[str] | None = None,
    ) -> None:
        self.cfg = config or load_config()
        self.cameras = tuple(cameras or self.cfg.cameras.default)
        for name in self.cameras:
            if name not in CAMERAS:
                raise ValueError(f"unknown camera {name!r}; cameras are {', '.join(CAMERAS)}")
        self.client = p.connect(p.GUI if gui else p.DIRECT)
        c = self.client
        p.resetSimulation(physicsClientId=c)
        p.setPhysicsEngineParameter(deterministicOverlappingPairs=1, numSolverIterations=60, physicsClientId=c)
        p.setTimeStep(self.cfg.physics.timestep, physicsClientId=c)
        p.setGravity(0, 0, self.cfg.physics.gravity, physicsClientId=c)
        r = self.cfg.robot
        self.robot = p.loadURDF(str(assets.panda_urdf(low_poly)), r.base, useFixedBase=True, physicsClientId=c)
        if low_poly:
            for link in range(-1, p.getNumJoints(self.robot, physicsClientId=c)):
                grey = (0.92, 0.92, 0.92, 1) if link < 7 else (0.25, 0.25, 0.28, 1)
                p.changeVisualShape(self.robot, link, rgbaColor=grey, physicsClientId=c)
        floor_visual = p.createVisualShape(
            p.GEOM_BOX, halfExtents=(4, 4, 0.01), rgbaColor=(0.55, 0.55, 0.58, 1), physicsClientId=c
        )
        self.floor = p.createMultiBody(
            0,
            p.createCollisionShape(p.GEOM_PLANE, physicsClientId=c),
            floor_visual,
            basePosition=(0, 0, self.cfg.floor_z),
            physicsClientId=c,
        )
        urdf = assets.write_urdf("furniture", assets.furniture_urdf(self.cfg))
        self.furniture = p.loadURDF(str(urdf), useFixedBase=True, physicsClientId=c)
        self.links = {
            p.getJointInfo(self.furniture, j, physicsClientId=c)[12].decode(): j
            for j in range(p.getNumJoints(self.furniture, physicsClientId=c))
        }
        self._handle_links = {self.links[f"{loc}-handle"]: loc for loc in assets.LOCATION_LINKS}
        door = self.cfg.cabinet.door
        self._lid_range = (-door.give, door.max_angle + door.give)  # what _hold_lid keeps the lid within
        for link in range(-1, len(self.links)):  # a released door must fall, not fall asleep mid-air
            p.changeDynamics(
                self.furniture, link, activationState=p.ACTIVATION_STATE_DISABLE_SLEEPING, physicsClientId=c
            )
        for finger in FINGER_JOINTS:
            p.changeDynamics(self.robot, finger, lateralFriction=FINGER_FRICTION, physicsClientId=c)
        self.holder = self._make_holder()
        self.items: dict[str, Item] = {}
        self.grasp: Grasp | None = None
        self._finger_hold: float | None = None  # finger target while a grasp is loosened
        self._limits = self._joint_limits()
        self._q = np.zeros(7)  # the arm's commanded joint targets (set by every reset)
        self._proj = p.computeProjectionMatrixFOV(
            self.cfg.cameras.fov, 1.0, self.cfg.cameras.near, self.cfg.cameras.far, physicsClientId=c
        )
        self._views = {
            name: p.computeViewMatrix(v.eye, v.target, (0, 0, 1), physicsClientId=c)
            for name, v in self.cfg.cameras.views.items()
        }
        self._textures: dict[str, int] = {}
        self.target_pos = np.array(r.home_ee)
        self.target_yaw = 0.0
        self.gripper = 0.0
        self.steps = 0
        self.reset_world()

    # -- world set-up (samplers and resets; never called by a learned skill) ------------------

    def reset_world(self) -> None:
        """Remove every item, close the drawers and the door, put the holder back, home the arm."""
        self.release()
        for item in list(self.items.values()):
            p.removeBody(item.body, physicsClientId=self.client)
        self.items.clear()
        for loc in assets.LOCATION_LINKS:
            self.set_location(loc, 0.0)
        self.place_holder()
        self.reset_arm()

    def reset_arm(self) -> None:
        """The arm back at its home configuration with the gripper open (the paper's arm reset)."""
        self.release()
        for j, q in zip(ARM_JOINTS, self.cfg.robot.home, strict=True):
            p.resetJointState(self.robot, j, q, physicsClientId=self.client)
        for j in FINGER_JOINTS:
            p.resetJointState(self.robot, j, self.cfg.robot.finger_open, physicsClientId=self.client)
        self.target_pos = np.array(self.cfg.robot.home_ee)
        self.target_yaw = 0.0
        self.gripper = 0.0
        # Settle onto the home end-effector target.
        self._command()
        for _ in range(30):
            p.stepSimulation(physicsClientId=self.client)

    def set_location(self, location: str, q: float) -> None:
        """Set a drawer's slide (metres) or the door's angle (radians) at once, and hold it there.

        What rests in a drawer moves with it (the holder, items), as it would if slid by hand.
        """
        joint = self.links[location]
        carried = self._contents(location) if location != "cabinet" else []
        p.resetJointState(self.furniture, joint, q, physicsClientId=self.client)
        if carried:
            dpos, dorn = self.link_pose(location)
            for body, local_pos, local_orn in carried:
                pos, orn = p.multiplyTransforms(dpos.tolist(), dorn.tolist(), local_pos, local_orn)
                p.resetBasePositionAndOrientation(body, pos, orn, physicsClientId=self.client)
                p.resetBaseVelocity(body, (0, 0, 0), (0, 0, 0), physicsClientId=self.client)
        friction = self.cfg.cabinet.door.friction if location == "cabinet" else self.cfg.chest.drawer.friction
        p.setJointMotorControl2(
            self.furniture, joint, p.VELOCITY_CONTROL, targetVelocity=0, force=friction, physicsClientId=self.client
        )

    def _contents(self, drawer: str) -> list[tuple[int, tuple[float, ...], tuple[float, ...]]]:
        """Bodies resting in a drawer, with their poses in the drawer's frame."""
        dr = self.cfg.chest.drawer
        dpos, dorn = self.link_pose(drawer)
        inv = p.invertTransform(dpos.tolist(), dorn.tolist())
        held = self.items[self.grasp.item].body if self.grasp is not None and self.grasp.item else None
        out = []
        for body in [self.holder, *(i.body for i in self.items.values())]:
            if body == held:
                continue
            pos, orn = p.getBasePositionAndOrientation(body, physicsClientId=self.client)
            local_pos, local_orn = p.multiplyTransforms(inv[0], inv[1], pos, orn)
            if (
                -0.01 <= local_pos[0] <= dr.inner_depth + 0.01
                and abs(local_pos[1]) <= dr.inner_half_width + 0.01
                and local_pos[2] <= dr.bottom_z + dr.inner_height + 0.05
            ):
                out.append((body, local_pos, local_orn))
        return out

    def location_q(self, location: str) -> float:
        return float(p.getJointState(self.furniture, self.links[location], physicsClientId=self.client)[0])

    def arm_in_furniture(self, depth: float = 0.003) -> bool:
        """Whether the arm reaches more than ``depth`` metres into the chest or the cabinet (a staged scene's check)."""
        p.performCollisionDetection(physicsClientId=self.client)
        contacts = p.getContactPoints(self.robot, self.furniture, physicsClientId=self.client)
        return any(c[8] < -depth for c in contacts)

    def place_holder(self, drawer_xy: Sequence[float] | None = None) -> None:
        """Stand the marker holder in the left drawer (drawer frame: depth from the front face, y)."""
        x, y = drawer_xy if drawer_xy is not None else self.cfg.holder.drawer_xy
        pos = self.drawer_point("left-drawer", (x, y, self.cfg.chest.drawer.bottom_z + 0.001))
        self._put(self.holder, pos)

    def park_holder(self) -> None:
        """Take the holder out of the drawer (skills that need the left drawer empty)."""
        x, y = self.cfg.holder.parked
        self._put(self.holder, (x, y, self.cfg.floor_z + 0.001))

    def _put(self, body: int, pos: Sequence[float]) -> None:
        p.resetBasePositionAndOrientation(body, pos, (0, 0, 0, 1), physicsClientId=self.client)
        p.resetBaseVelocity(body, (0, 0, 0), (0, 0, 0), physicsClientId=self.client)

    def drawer_point(self, drawer: str, local: Sequence[float]) -> tuple[float, float, float]:
        """World coordinates of a point given in a drawer's frame (origin at its front face)."""
        state = p.getLinkState(
            self.furniture, self.links[drawer], computeForwardKinematics=True, physicsClientId=self.client
        )
        pos, _ = p.multiplyTransforms(state[4], state[5], local, (0, 0, 0, 1))
        return (float(pos[0]), float(pos[1]), float(pos[2]))

    def add_object(self, name: str, model: int, pos: Sequence[float] | np.ndarray, yaw: float = 0.0) -> Item:
        """Add a random_urdfs object, scaled to fit the gripper."""
        scale = assets.object_scale(model, self.cfg.items.max_extent)
        orn = p.getQuaternionFromEuler((0, 0, yaw))
        body = p.loadURDF(str(assets.object_urdf(model)), pos, orn, globalScaling=scale, physicsClientId=self.client)
        p.changeDynamics(
            body,
            -1,
            mass=self.cfg.items.mass,
            lateralFriction=self.cfg.items.lateral_friction,
            rollingFriction=0.001,
            spinningFriction=0.001,
            physicsClientId=self.client,
        )
        item = Item(name, "object", body, model=model)
        self.items[name] = item
        return item

    def add_marker(
        self, name: str, look: dict[str, str], pos: Sequence[float] | np.ndarray, orn: Sequence[float] = (0, 0, 0, 1)
    ) -> Item:
        """Add a marker: a thin cylinder with a body colour, an accent colour and a pattern."""
        m = self.cfg.marker
        c = self.client
        shape = p.createCollisionShape(p.GEOM_CYLINDER, radius=m.radius, height=m.length, physicsClientId=c)
        visual = p.createVisualShape(
            p.GEOM_CYLINDER, radius=m.radius, length=m.length, rgbaColor=(1, 1, 1, 1), physicsClientId=c
        )
        body = p.createMultiBody(m.mass, shape, visual, pos, orn, physicsClientId=c)
        p.changeDynamics(
            body, -1, lateralFriction=1.0, rollingFriction=0.002, spinningFriction=0.002, physicsClientId=c
        )
        p.changeVisualShape(body, -1, textureUniqueId=self._texture(look), physicsClientId=c)
        item = Item(name, "marker", body, look=dict(look))
        self.items[name] = item
        return item

    def _texture(self, look: dict[str, str]) -> int:
        key = f"{look['body']}-{look['accent']}-{look['pattern']}"
        if key not in self._textures:
            from sim.textures import marker_texture

            self._textures[key] = int(p.loadTexture(str(marker_texture(look)), physicsClientId=self.client))
        return self._textures[key]

    def _make_holder(self) -> int:
        h = self.cfg.holder
        c = self.client
        wall = (h.outer_half - h.inner_half) / 2
        mid = h.inner_half + wall
        halves = [
            (h.outer_half, h.outer_half, 0.004),
            (wall, h.outer_half, h.height / 2),
            (wall, h.outer_half, h.height / 2),
            (h.outer_half, wall, h.height / 2),
            (h.outer_half, wall, h.height / 2),
        ]
        centers = [
            (0, 0, 0.004),
            (mid, 0, h.height / 2),
            (-mid, 0, h.height / 2),
            (0, mid, h.height / 2),
            (0, -mid, h.height / 2),
        ]
        col = p.createCollisionShapeArray(
            [p.GEOM_BOX] * 5, halfExtents=halves, collisionFramePositions=centers, physicsClientId=c
        )
        vis = p.createVisualShapeArray(
            [p.GEOM_BOX] * 5,
            halfExtents=halves,
            visualFramePositions=centers,
            rgbaColors=[h.rgba] * 5,
            physicsClientId=c,
        )
        body = p.createMultiBody(h.mass, col, vis, (0, 0, 1), physicsClientId=c)
        p.changeDynamics(body, -1, lateralFriction=0.8, physicsClientId=c)
        return int(body)

    # -- control --------------------------------------------------------------------------------

    def step(self, action: Sequence[float] | np.ndarray) -> None:
        """Apply one 5-D action: dx, dy, dz (cm), d-yaw (rad), gripper (0 open, 1 close).

        Translations and rotation are clipped to the per-step bounds of ``scene.yaml`` and the
        target to the workspace box.

        Raises:
            ValueError: the action is not 5 finite numbers.

        """
        a = np.asarray(action, dtype=float)
        if a.shape != (5,):
            raise ValueError(f"an action is 5 numbers (dx, dy, dz, d-yaw, gripper); got shape {a.shape}")
        if not np.all(np.isfinite(a)):
            raise ValueError(f"the action has a NaN or infinite entry: {a.tolist()}")
        r = self.cfg.robot
        delta = np.clip(a[:3], -r.max_translation_cm, r.max_translation_cm) / 100.0
        end_pos = np.clip(self.target_pos + delta, r.workspace.low, r.workspace.high)
        end_yaw = float(
            np.clip(self.target_yaw + np.clip(a[3], -r.max_rotation, r.max_rotation), -np.pi / 2, np.pi / 2)
        )
        self.gripper = 1.0 if a[4] >= 0.5 else 0.0
        if self.gripper == 0.0:
            self.release()
        # The arm's joint targets move from the last command's to this one's over the first
        # `physics.ramp` physics steps, as a real arm's controller interpolates between
        # commands. Set at once (`ramp: 1`, the first sessions' world) the hand reached its
        # target within a few physics steps and stood still for the rest, so a drawer held by
        # its knob moved at up to 1.6 m/s and then not at all within each step, and what lay in
        # it slid 5 cm on average as the drawer opened (docs/sim.md, "Action").
        self.target_pos, self.target_yaw = end_pos, end_yaw
        start_q, end_q = self._q, self._ik()
        ramp = self.cfg.physics.ramp  # at most substeps (sim/config.py)
        for k in range(1, self.cfg.physics.substeps + 1):
            if k <= ramp:
                self._drive(end_q if k == ramp else start_q + (k / ramp) * (end_q - start_q))
            p.stepSimulation(physicsClientId=self.client)
            self._hold_lid()
        if self.gripper == 1.0 and self.grasp is None:
            self._try_grasp()
        self.steps += 1

    def _hold_lid(self) -> None:
        """Keep the cabinet's lid within its hinge's range, give or take ``door.give``.

        The lid and the cabinet's walls are links of the furniture's one multibody, which does not
        collide with itself, so only the hinge's limit holds the lid; PyBullet's limit stops motion
        from rest but does not undo a violation. A hand pressing on the shut lid pushed it 0.5 rad
        into the cabinet, where it stayed (docs/journal.md, "A thirty-third session"); a real lid
        rests on the walls, and an open one on a stop behind the cabinet. Only the arm's steps hold
        it: the set-up's settling steps (resets, samplers, ``oracle.settle_physics``) never press it.
        """
        (low, high), j = self._lid_range, self.links["cabinet"]
        q, v = p.getJointState(self.furniture, j, physicsClientId=self.client)[:2]
        if q < low:
            p.resetJointState(self.furniture, j, low, max(v, 0.0), physicsClientId=self.client)
        elif q > high:
            p.resetJointState(self.furniture, j, high, min(v, 0.0), physicsClientId=self.client)

    def _command(self) -> None:
        """Drive the arm to the current target at once (set-up, resets and restores)."""
        self._drive(self._ik())

    def _ik(self) -> np.ndarray:
        """The arm's joint angles that put the end-effector at the target pose."""
        orn = p.getQuaternionFromEuler((np.pi, 0.0, self.target_yaw))
        ll, ul, jr, rest = self._limits
        q = p.calculateInverseKinematics(
            self.robot,
            EE_LINK,
            self.target_pos.tolist(),
            orn,
            lowerLimits=ll,
            upperLimits=ul,
            jointRanges=jr,
            restPoses=rest,
            maxNumIterations=30,
            residualThreshold=1e-4,
            physicsClientId=self.client,
        )
        return np.array(q[:7])

    def _drive(self, q: np.ndarray) -> None:
        """Command the arm's joints to ``q`` and the fingers to the gripper's state."""
        c = self.client
        r = self.cfg.robot
        self._q = q
        p.setJointMotorControlArray(
            self.robot,
            ARM_JOINTS,
            p.POSITION_CONTROL,
            targetPositions=q.tolist(),
            forces=[r.arm_force] * 7,
            positionGains=[0.3] * 7,
            physicsClientId=c,
        )
        finger = r.finger_open if not self.gripper else (self._finger_hold or 0.0)
        p.setJointMotorControlArray(
            self.robot,
            FINGER_JOINTS,
            p.POSITION_CONTROL,
            targetPositions=[finger] * 2,
            forces=[r.finger_force] * 2,
            physicsClientId=c,
        )

    def _joint_limits(self) -> tuple[list[float], list[float], list[float], list[float]]:
        ll, ul, jr, rest = [], [], [], []
        home = [*self.cfg.robot.home, self.cfg.robot.finger_open, self.cfg.robot.finger_open]
        movable = [
            j
            for j in range(p.getNumJoints(self.robot, physicsClientId=self.client))
            if p.getJointInfo(self.robot, j, physicsClientId=self.client)[2] != p.JOINT_FIXED
        ]
        for i, j in enumerate(movable):
            info = p.getJointInfo(self.robot, j, physicsClientId=self.client)
            ll.append(info[8])
            ul.append(info[9])
            jr.append(info[9] - info[8])
            rest.append(home[i])
        return ll, ul, jr, rest

    def _try_grasp(self) -> None:
        """Hold what both fingers touch: an item (fixed) or a handle (point-to-point)."""
        c = self.client
        if self.finger_gap() < 0.003:
            return  # the fingers met: nothing is between them
        touching = []
        for finger in FINGER_JOINTS:
            contacts = p.getContactPoints(bodyA=self.robot, linkIndexA=finger, physicsClientId=c)
            touching.append({(pt[2], pt[4]) for pt in contacts})
        both = touching[0] & touching[1]
        if not both:
            return
        by_body = {item.body: item for item in self.items.values()}
        ee = p.getLinkState(self.robot, EE_LINK, physicsClientId=c)
        for body, link in sorted(both):
            if body in by_body:
                self._weld(by_body[body].name)
                return
            if body == self.furniture and link in self._handle_links:
                hs = p.getLinkState(self.furniture, link, physicsClientId=c)
                inv = p.invertTransform(hs[0], hs[1])
                local, _ = p.multiplyTransforms(inv[0], inv[1], ee[0], (0, 0, 0, 1))
                cid = p.createConstraint(
                    self.robot,
                    EE_LINK,
                    self.furniture,
                    link,
                    p.JOINT_POINT2POINT,
                    (0, 0, 0),
                    (0, 0, 0),
                    local,
                    physicsClientId=c,
                )
                p.changeConstraint(cid, maxForce=300, physicsClientId=c)
                self.grasp = Grasp(cid, handle=self._handle_links[link])
                return

    def loosen(self) -> bool:
        """Relax the grip on a held item so it can turn about the pinch point (a loose grasp).

        Used by the scripted marker re-orientation: a marker pinched near one end swings down
        under gravity to hang vertically, as the paper's robot turns it against the desk edge.
        """
        if self.grasp is None or self.grasp.item is None:
            return False
        c = self.client
        body = self.items[self.grasp.item].body
        p.removeConstraint(self.grasp.constraint, physicsClientId=c)
        ee = p.getLinkState(self.robot, EE_LINK, physicsClientId=c)
        pos, orn = p.getBasePositionAndOrientation(body, physicsClientId=c)
        inv = p.invertTransform(pos, orn)
        local, _ = p.multiplyTransforms(inv[0], inv[1], ee[0], (0, 0, 0, 1))
        cid = p.createConstraint(
            self.robot, EE_LINK, body, -1, p.JOINT_POINT2POINT, (0, 0, 0), (0, 0, 0), local, physicsClientId=c
        )
        p.changeConstraint(cid, maxForce=200, physicsClientId=c)
        self.grasp = Grasp(cid, item=self.grasp.item)
        # A relaxed pinch: the fingers ease off to just wider than the item, which now turns
        # about the pinch point between the pads.
        self._finger_hold = self.finger_gap() / 2 + 0.002
        self._command()
        return True

    def tighten(self) -> None:
        """Grip a loosely held item firmly again, in whatever pose it now hangs."""
        if self.grasp is None or self.grasp.item is None:
            return
        item = self.grasp.item
        p.removeConstraint(self.grasp.constraint, physicsClientId=self.client)
        self.grasp = None
        self._finger_hold = None
        self._command()
        for _ in range(10):  # squeeze again
            p.stepSimulation(physicsClientId=self.client)
        self._weld(item)

    def _weld(self, item: str) -> None:
        """Join an item to the hand in its current pose relative to the fingertips."""
        c = self.client
        body = self.items[item].body
        ee = p.getLinkState(self.robot, EE_LINK, physicsClientId=c)
        pos, orn = p.getBasePositionAndOrientation(body, physicsClientId=c)
        inv = p.invertTransform(ee[0], ee[1])
        rel_pos, rel_orn = p.multiplyTransforms(inv[0], inv[1], pos, orn)
        cid = p.createConstraint(
            self.robot,
            EE_LINK,
            body,
            -1,
            p.JOINT_FIXED,
            (0, 0, 0),
            rel_pos,
            (0, 0, 0),
            rel_orn,
            (0, 0, 0, 1),
            physicsClientId=c,
        )
        p.changeConstraint(cid, maxForce=200, physicsClientId=c)
        self.grasp = Grasp(cid, item=item)

    def release(self) -> None:
        """Let go of whatever is held."""
        if self.grasp is not None:
            p.removeConstraint(self.grasp.constraint, physicsClientId=self.client)
            self.grasp = None
        self._finger_hold = None

    def hold(self, item: str) -> None:
        """Close the fingers on an item already between them and hold it (start-state set-up)."""
        c = self.client
        body = self.items[item].body
        pos, orn = p.getBasePositionAndOrientation(body, physicsClientId=c)
        # Hold the item still in the world while the fingers close on it, like a hand passing it.
        pin = p.createConstraint(
            body, -1, -1, -1, p.JOINT_FIXED, (0, 0, 0), (0, 0, 0), pos, (0, 0, 0, 1), orn, physicsClientId=c
        )
        self.gripper = 1.0
        self._command()
        for _ in range(60):
            p.stepSimulation(physicsClientId=c)
            self._try_grasp()
            if self.grasp is not None:
                break
        p.removeConstraint(pin, physicsClientId=c)
        if self.grasp is None or self.grasp.item != item:
            self.release()
            raise RuntimeError(f"could not close the gripper on {item}")

    def hand_over(self, item: str) -> bool:
        """Set-up: a person puts an item between the robot's fingers where the hand is now and they close on it.

        The fingers open first (letting go of anything held); the item keeps its orientation.
        False, the item let go, if the fingers cannot close on it there.
        """
        c = self.client
        self.release()
        self.gripper = 0.0
        self._command()
        for _ in range(40):
            p.stepSimulation(physicsClientId=c)
        body = self.items[item].body
        ee, _ = self.ee_pose()
        _, orn = p.getBasePositionAndOrientation(body, physicsClientId=c)
        p.resetBasePositionAndOrientation(body, ee.tolist(), orn, physicsClientId=c)
        p.resetBaseVelocity(body, (0, 0, 0), (0, 0, 0), physicsClientId=c)
        try:
            self.hold(item)
        except RuntimeError:
            return False
        return True

    # -- privileged reads (ground truth, samplers, oracles; never a learned skill) --------------

    def ee_pose(self) -> tuple[np.ndarray, float]:
        """End-effector position and yaw, measured."""
        state = p.getLinkState(self.robot, EE_LINK, computeForwardKinematics=True, physicsClientId=self.client)
        yaw = p.getEulerFromQuaternion(state[5])[2]
        return np.array(state[4]), float(yaw)

    def pose(self, body: int) -> tuple[np.ndarray, np.ndarray]:
        pos, orn = p.getBasePositionAndOrientation(body, physicsClientId=self.client)
        return np.array(pos), np.array(orn)

    def link_pose(self, link: str) -> tuple[np.ndarray, np.ndarray]:
        state = p.getLinkState(
            self.furniture, self.links[link], computeForwardKinematics=True, physicsClientId=self.client
        )
        return np.array(state[4]), np.array(state[5])

    def finger_gap(self) -> float:
        return sum(float(p.getJointState(self.robot, j, physicsClientId=self.client)[0]) for j in FINGER_JOINTS)

    def aabb(self, body: int) -> tuple[np.ndarray, np.ndarray]:
        lo, hi = p.getAABB(body, physicsClientId=self.client)
        return np.array(lo), np.array(hi)

    # -- observation ----------------------------------------------------------------------------

    def render(self, cameras: Sequence[str] | None = None) -> np.ndarray:
        """RGB images, shape (n_cameras, H, W, 3), uint8: the only thing a learned skill sees."""
        names = self.cameras if cameras is None else tuple(cameras)
        cfg = self.cfg.cameras
        out = np.empty((len(names), cfg.height, cfg.width, 3), dtype=np.uint8)
        for i, name in enumerate(names):
            img = self._camera_image(name, p.ER_NO_SEGMENTATION_MASK)
            out[i] = np.asarray(img[2], dtype=np.uint8).reshape(cfg.height, cfg.width, 4)[..., :3]
        return out

    def segmentation(self, cameras: Sequence[str] | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Per pixel of each camera's view, the body and its link it shows (-1: none; the base link -1).

        Two int arrays of shape (n_cameras, H, W), from PyBullet's segmentation mask with the very
        view and projection of :meth:`render`. Privileged, for measuring the scene (how many pixels
        of a camera show the door or an item); never shown to a learned skill.
        """
        names = self.cameras if cameras is None else tuple(cameras)
        cfg = self.cfg.cameras
        masks = [self._camera_image(name, p.ER_SEGMENTATION_MASK_OBJECT_AND_LINKINDEX)[4] for name in names]
        seg = np.asarray(masks).reshape(len(names), cfg.height, cfg.width)
        shown = seg >= 0
        return np.where(shown, seg & ((1 << 24) - 1), -1), np.where(shown, (seg >> 24) - 1, -1)

    def _camera_image(self, name: str, flags: int) -> tuple[Any, ...]:
        """PyBullet's image tuple for one of the five cameras (the wrist's view follows the hand)."""
        cfg = self.cfg.cameras
        image: tuple[Any, ...] = p.getCameraImage(
            cfg.width,
            cfg.height,
            self._wrist_view() if name == "wrist" else self._views[name],
            self._proj,
            renderer=p.ER_TINY_RENDERER,
            shadow=0,
            flags=flags,
            physicsClientId=self.client,
        )
        return image

    def render_view(self) -> np.ndarray:
        """A larger view of the whole scene, for people (videos, ``render --view``)."""
        v = self.cfg.cameras.scene_view
        c = self.client
        view = p.computeViewMatrix(v.eye, v.target, (0, 0, 1), physicsClientId=c)
        proj = p.computeProjectionMatrixFOV(55, v.width / v.height, 0.05, 4.0, physicsClientId=c)
        img = p.getCameraImage(
            v.width,
            v.height,
            view,
            proj,
            renderer=p.ER_TINY_RENDERER,
            shadow=1,
            flags=p.ER_NO_SEGMENTATION_MASK,
            physicsClientId=c,
        )
        return np.asarray(img[2], dtype=np.uint8).reshape(v.height, v.width, 4)[..., :3]

    def _wrist_view(self) -> list[float]:
        w = self.cfg.cameras.wrist
        state = p.getLinkState(self.robot, HAND_LINK, computeForwardKinematics=True, physicsClientId=self.client)
        rot = np.array(p.getMatrixFromQuaternion(state[5])).reshape(3, 3)
        eye = np.array(state[4]) + rot @ np.array(w.offset)
        target = eye + rot @ np.array([0.0, 0.0, w.look])
        up = rot @ np.array([1.0, 0.0, 0.0])
        return list(p.computeViewMatrix(eye.tolist(), target.tolist(), up.tolist(), physicsClientId=self.client))

    # -- snapshots --------------------------------------------------------------------------------

    def snapshot(self) -> Snapshot:
        held = (self.grasp.item, self.grasp.handle) if self.grasp else None
        return Snapshot(
            p.saveState(physicsClientId=self.client),
            self.target_pos.copy(),
            self.target_yaw,
            self.gripper,
            held,
            tuple(self.items),
        )

    def restore(self, snap: Snapshot) -> None:
        """Return to a snapshot taken with the same items in the scene."""
        if tuple(self.items) != snap.items:
            raise ValueError("the scene's items changed since the snapshot")
        self.release()
        p.restoreState(snap.state_id, physicsClientId=self.client)
        self.target_pos, self.target_yaw, self.gripper = snap.target_pos.copy(), snap.target_yaw, snap.gripper
        self._command()
        if snap.grasp is not None:
            self._try_grasp()

    def forget(self, snap: Snapshot) -> None:
        """Free a snapshot's saved physics state (pybullet keeps each until removed)."""
        p.removeState(snap.state_id, physicsClientId=self.client)

    def close(self) -> None:
        if p.isConnected(self.client):
            p.disconnect(self.client)

    def __enter__(self) -> DeskScene:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    @property
    def data_dir(self) -> Path:
        return assets.DATA
