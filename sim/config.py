"""The scene's geometry and settings, read from ``sim/scene.yaml`` and validated on load.

Every dimension of the desk, the drawers, the cabinet, the cameras and the robot lives in that
file; code reads it through these models and repeats no constant.
"""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path
from typing import Any

import yaml
from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

SCENE_YAML = Path(__file__).with_name("scene.yaml")
CAMERAS = ("wrist", "left-shoulder", "right-shoulder", "left-waist", "right-waist")

Vec2 = tuple[float, float]
Vec3 = tuple[float, float, float]


class _Model(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid")


class Physics(_Model):
    timestep: float = Field(gt=0)
    substeps: int = Field(ge=1)
    gravity: float
    ramp: int = Field(default=1, ge=1)  # physics steps over which the arm's joint targets move to a command

    @model_validator(mode="after")
    def _ramp_within_step(self) -> Physics:
        if self.ramp > self.substeps:
            raise ValueError(
                f"ramp ({self.ramp}) is physics steps within a control step: at most substeps ({self.substeps})"
            )
        return self


class Box2(_Model):
    low: Vec2
    high: Vec2


class Box3(_Model):
    low: Vec3
    high: Vec3


class Robot(_Model):
    urdf: str
    base: Vec3
    home: tuple[float, float, float, float, float, float, float]
    home_ee: Vec3
    max_translation_cm: float = Field(gt=0)
    max_rotation: float = Field(gt=0)
    workspace: Box3
    finger_open: float
    finger_force: float
    arm_force: float


class Desk(_Model):
    center: Vec3
    half_extents: Vec3
    rgba: tuple[float, float, float, float]
    region: Box2


class Drawer(_Model):
    travel: float
    opened_above: float
    shut_below: float
    inner_depth: float
    inner_height: float
    front_height: float
    inner_half_width: float
    bottom_z: float
    damping: float
    friction: float
    rgba: tuple[float, float, float, float]
    centers_y: dict[str, float]


class Chest(_Model):
    front_x: float
    depth: float
    half_width: float
    height: float
    wall: float
    rgba: tuple[float, float, float, float]
    drawer: Drawer


class Door(_Model):
    max_angle: float
    give: float = Field(ge=0.0)
    opened_above: float
    shut_below: float
    damping: float
    friction: float
    rgba: tuple[float, float, float, float]


class Cabinet(_Model):
    center: Vec2
    half_size: Vec2
    height: float
    wall: float
    rgba: tuple[float, float, float, float]
    door: Door


class Handle(_Model):
    rgba: tuple[float, float, float, float]
    radius: float
    length: float
    standoff: float
    knob_length: float
    knob_standoff: float
    knob_height: float


class Holder(_Model):
    outer_half: float
    inner_half: float
    height: float
    mass: float
    rgba: tuple[float, float, float, float]
    drawer_xy: Vec2
    parked: Vec2


class Marker(_Model):
    radius: float
    length: float
    mass: float


class Items(_Model):
    max_extent: float
    mass: float
    lateral_friction: float


class View(_Model):
    eye: Vec3
    target: Vec3


class SceneView(View):
    width: int
    height: int


class Wrist(_Model):
    offset: Vec3
    look: float


class Cameras(_Model):
    width: int
    height: int
    fov: float
    near: float
    far: float
    default: tuple[str, ...]
    views: dict[str, View]
    wrist: Wrist
    scene_view: SceneView

    @field_validator("default")
    @classmethod
    def _known(cls, names: tuple[str, ...]) -> tuple[str, ...]:
        for n in names:
            if n not in CAMERAS:
                raise ValueError(f"unknown camera {n!r}; cameras are {', '.join(CAMERAS)}")
        return names


class SceneConfig(_Model):
    """The whole of ``sim/scene.yaml``."""

    physics: Physics
    robot: Robot
    floor_z: float
    desk: Desk
    chest: Chest
    cabinet: Cabinet
    handle: Handle
    holder: Holder
    marker: Marker
    items: Items
    cameras: Cameras

    def replace(self, section: str, **fields: Any) -> SceneConfig:
        """A validated copy with ``fields`` of one section changed: ``cfg.replace("physics", ramp=1)``.

        For probes of another world (the cached configuration itself is never changed).
        """
        data = self.model_dump()
        data[section] = {**data[section], **fields}
        return SceneConfig.model_validate(data)


@lru_cache(maxsize=4)
def load_config(path: Path = SCENE_YAML) -> SceneConfig:
    """Read and validate a scene file (cached: the file is data, not state)."""
    return SceneConfig.model_validate(yaml.safe_load(path.read_text()))
