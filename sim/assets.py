"""Bodies of the scene built from ``scene.yaml``: the furniture URDF, the Panda, markers, the holder.

The furniture (desk, chest of drawers, cabinet) is one fixed multibody written as URDF text from
the configuration, so that its drawers are prismatic joints, its door a revolute joint, and each
handle a link of its own (the grasp logic recognises a handle by its link).
"""

from __future__ import annotations

import functools
import hashlib
import re
import tempfile
from pathlib import Path

import numpy as np
import pybullet_data

from sim.config import SceneConfig

DATA = Path(pybullet_data.getDataPath())
LOCATION_LINKS = ("left-drawer", "right-drawer", "cabinet")


def _material(color: str) -> str:
    return "rgba_" + color.replace(" ", "_").replace(".", "p")


def _box(xyz: tuple[float, ...], half: tuple[float, ...], rgba: tuple[float, ...]) -> str:
    size = " ".join(f"{2 * h:.5f}" for h in half)
    origin = f'<origin xyz="{" ".join(f"{v:.5f}" for v in xyz)}" rpy="0 0 0"/>'
    color = " ".join(f"{c:.3f}" for c in rgba)
    return (
        f'<visual>{origin}<geometry><box size="{size}"/></geometry>'
        f'<material name="{_material(color)}"><color rgba="{color}"/></material></visual>'
        f'<collision>{origin}<geometry><box size="{size}"/></geometry></collision>'
    )


def _cylinder(
    xyz: tuple[float, ...], rpy: tuple[float, ...], radius: float, length: float, rgba: tuple[float, ...]
) -> str:
    origin = f'<origin xyz="{" ".join(f"{v:.5f}" for v in xyz)}" rpy="{" ".join(f"{v:.5f}" for v in rpy)}"/>'
    color = " ".join(f"{c:.3f}" for c in rgba)
    geom = f'<geometry><cylinder radius="{radius:.5f}" length="{length:.5f}"/></geometry>'
    return (
        f'<visual>{origin}{geom}<material name="{_material(color)}"><color rgba="{color}"/></material></visual>'
        f"<collision>{origin}{geom}</collision>"
    )


def _link(name: str, shapes: list[str], mass: float = 0.0, com: tuple[float, ...] = (0.0, 0.0, 0.0)) -> str:
    """A link; ``com`` is its centre of mass in the link frame (the joint's origin by default)."""
    origin = f'<origin xyz="{" ".join(f"{v:.5f}" for v in com)}" rpy="0 0 0"/>'
    inertia = '<inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>'
    return f'<link name="{name}"><inertial>{origin}<mass value="{mass}"/>{inertia}</inertial>{"".join(shapes)}</link>'


def _joint(
    name: str,
    kind: str,
    parent: str,
    child: str,
    xyz: tuple[float, ...],
    axis: tuple[float, ...] = (1, 0, 0),
    limits: tuple[float, float] = (0.0, 0.0),
    damping: float = 0.0,
    friction: float = 0.0,
) -> str:
    origin = f'<origin xyz="{" ".join(f"{v:.5f}" for v in xyz)}" rpy="0 0 0"/>'
    extra = ""
    if kind != "fixed":
        extra = (
            f'<axis xyz="{" ".join(str(a) for a in axis)}"/>'
            f'<limit lower="{limits[0]}" upper="{limits[1]}" effort="200" velocity="2"/>'
            f'<dynamics damping="{damping}" friction="{friction}"/>'
        )
    return f'<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>{origin}{extra}</joint>'


def furniture_urdf(cfg: SceneConfig) -> str:
    """URDF text of the desk, the chest with two drawers, and the cabinet with its door."""
    d, ch, cab, h = cfg.desk, cfg.chest, cfg.cabinet, cfg.handle
    dr = ch.drawer
    w = ch.wall
    base: list[str] = [_box(d.center, d.half_extents, d.rgba)]
    # Chest shell: top, back, outer sides and the divider between the drawers.
    cx = ch.front_x + ch.depth / 2
    base.append(_box((cx, 0, ch.height - w / 2), (ch.depth / 2, ch.half_width, w / 2), ch.rgba))
    base.append(_box((ch.front_x + ch.depth - w / 2, 0, ch.height / 2), (w / 2, ch.half_width, ch.height / 2), ch.rgba))
    for y in (-ch.half_width + w / 2, ch.half_width - w / 2, 0.0):
        base.append(_box((cx, y, ch.height / 2), (ch.depth / 2, w / 2, ch.height / 2), ch.rgba))
    # Cabinet shell: four walls on the desk; the desk is its floor.
    (kx, ky), (hx, hy) = cab.center, cab.half_size
    for xyz, half in (
        ((kx, ky - hy + w / 2, cab.height / 2), (hx, w / 2, cab.height / 2)),
        ((kx, ky + hy - w / 2, cab.height / 2), (hx, w / 2, cab.height / 2)),
        ((kx - hx + w / 2, ky, cab.height / 2), (w / 2, hy, cab.height / 2)),
        ((kx + hx - w / 2, ky, cab.height / 2), (w / 2, hy, cab.height / 2)),
    ):
        base.append(_box(xyz, half, cab.rgba))
    # A stop behind the cabinet, in the cameras' view and the arm's way. The furniture is one multibody
    # that does not collide with itself, so the lid never touches it (nor the walls): what holds the lid
    # is its hinge's range, kept by DeskScene._hold_lid.
    base.append(_box((kx, ky + hy + 0.031, cab.height + 0.06), (hx * 0.6, 0.006, 0.06), cab.rgba))
    links = [_link("desk", base)]
    joints: list[str] = []

    # Drawers: link frame at the drawer's front face when closed, at desk height.
    iw, idp, ih, bz = dr.inner_half_width, dr.inner_depth, dr.inner_height, dr.bottom_z
    for name, y in dr.centers_y.items():
        shapes = [
            _box((idp / 2, 0, bz - w / 2), (idp / 2 + w, iw + w, w / 2), dr.rgba),  # bottom
            _box((-w / 2, 0, dr.front_height / 2), (w / 2, iw + w, dr.front_height / 2), dr.rgba),  # front panel
            _box((idp + w / 2, 0, (bz + ih) / 2), (w / 2, iw + w, (bz + ih) / 2), dr.rgba),  # back
            _box((idp / 2, iw + w / 2, (bz + ih) / 2), (idp / 2, w / 2, (bz + ih) / 2), dr.rgba),
            _box((idp / 2, -iw - w / 2, (bz + ih) / 2), (idp / 2, w / 2, (bz + ih) / 2), dr.rgba),
        ]
        links.append(_link(name, shapes, mass=1.0))
        joints.append(
            _joint(
                f"{name}-slide",
                "prismatic",
                "desk",
                name,
                (ch.front_x, y, 0.0),
                axis=(-1, 0, 0),
                limits=(0.0, dr.travel),
                damping=dr.damping,
                friction=dr.friction,
            )
        )
        knob_x = -w - h.knob_standoff
        handle = [
            _cylinder((knob_x, 0, h.knob_height), (0, 0, 0), h.radius, h.knob_length, h.rgba),
            _box((knob_x / 2, 0, h.knob_height - h.knob_length / 4), (abs(knob_x) / 2, 0.005, 0.005), h.rgba),
        ]
        links.append(_link(f"{name}-handle", handle, mass=0.05))
        joints.append(_joint(f"{name}-handle-fix", "fixed", name, f"{name}-handle", (0, 0, 0)))

    # Cabinet door: a lid hinged along the back (+y) edge; positive angles lift its front edge.
    # Its weight acts at its middle, so that gravity holds it shut, lets it lean on the stop past
    # vertical, and closes it once pushed back past vertical (with its mass at the hinge, before
    # the twenty-first session, it stayed at any angle it was left at).
    door = [_box((0, -hy, w / 2), (hx, hy, w / 2), cab.door.rgba)]
    links.append(_link("cabinet", door, mass=0.6, com=(0, -hy, w / 2)))
    joints.append(
        _joint(
            "cabinet-hinge",
            "revolute",
            "desk",
            "cabinet",
            (kx, ky + hy, cab.height),
            axis=(-1, 0, 0),
            limits=(0.0, cab.door.max_angle),
            damping=cab.door.damping,
            friction=cab.door.friction,
        )
    )
    # The door's bar runs along its front edge, on stand-offs: reachable from above when the
    # door is shut, and on top of it when the door stands open.
    fy = -2 * hy - h.standoff
    handle = [
        _cylinder((0, fy, w / 2), (0, np.pi / 2, 0), h.radius, h.length, h.rgba),
        _box((0.04, -2 * hy - h.standoff / 2, w / 2), (0.005, h.standoff / 2, 0.004), h.rgba),
        _box((-0.04, -2 * hy - h.standoff / 2, w / 2), (0.005, h.standoff / 2, 0.004), h.rgba),
    ]
    links.append(_link("cabinet-handle", handle, mass=0.05))
    joints.append(_joint("cabinet-handle-fix", "fixed", "cabinet", "cabinet-handle", (0, 0, 0)))
    return f'<?xml version="1.0"?><robot name="ember-desk">{"".join(links)}{"".join(joints)}</robot>'


@functools.lru_cache(maxsize=1)
def _cache_dir() -> Path:
    return Path(tempfile.mkdtemp(prefix="ember-tamp-assets-"))


def write_urdf(name: str, text: str) -> Path:
    """Write generated URDF text to this process's asset directory (content-addressed)."""
    path = _cache_dir() / f"{name}-{hashlib.sha1(text.encode()).hexdigest()[:12]}.urdf"
    if not path.exists():
        tmp = path.with_suffix(".tmp")
        tmp.write_text(text)
        tmp.replace(path)
    return path


@functools.lru_cache(maxsize=2)
def panda_urdf(low_poly: bool) -> Path:
    """The Panda's URDF; with ``low_poly`` its visuals are its (much simpler) collision meshes."""
    stock = DATA / "franka_panda" / "panda.urdf"
    if not low_poly:
        return stock
    text = stock.read_text()
    meshes = DATA / "franka_panda" / "meshes"
    text = re.sub(
        r"package://meshes/visual/(\w+)\.(obj|dae|stl)", lambda m: str(meshes / "collision" / f"{m.group(1)}.obj"), text
    )
    text = text.replace("package://meshes/", f"{meshes}/")
    return write_urdf("panda-low-poly", text)


@functools.cache
def _raw_vertices(model: int) -> np.ndarray:
    obj = DATA / "random_urdfs" / f"{model:03d}" / f"{model:03d}.obj"
    vertices = [line.split()[1:4] for line in obj.read_text().splitlines() if line.startswith("v ")]
    scaled: np.ndarray = np.asarray(vertices, dtype=float) * 0.015  # the URDF's mesh scale
    return scaled


def object_scale(model: int, max_extent: float) -> float:
    """GlobalScaling that makes random_urdfs model ``model`` at most ``max_extent`` across."""
    v = _raw_vertices(model)
    return max_extent / float((v.max(0) - v.min(0)).max())


def object_vertices(model: int, max_extent: float) -> np.ndarray:
    """The model's mesh vertices in its body frame, at scene scale (for oracles and truth)."""
    scaled: np.ndarray = _raw_vertices(model) * object_scale(model, max_extent)
    return scaled


def object_urdf(model: int) -> Path:
    return DATA / "random_urdfs" / f"{model:03d}" / f"{model:03d}.urdf"
