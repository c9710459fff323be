"""Procedural marker textures: a body colour, an accent colour and a pattern, as a small PNG."""

from __future__ import annotations

import functools
import tempfile
from pathlib import Path

import numpy as np

from sim.config import SCENE_YAML


@functools.lru_cache(maxsize=1)
def _palette() -> dict[str, tuple[float, float, float]]:
    import yaml

    doc = yaml.safe_load(SCENE_YAML.with_name("objects.yaml").read_text())
    return {k: tuple(v) for k, v in doc["palette"].items()}


@functools.lru_cache(maxsize=1)
def _dir() -> Path:
    return Path(tempfile.mkdtemp(prefix="ember-tamp-textures-"))


def marker_texture(look: dict[str, str], size: int = 32) -> Path:
    """Write (once per process) and return the texture PNG for a marker look."""
    import imageio.v3 as iio

    path = _dir() / f"{look['body']}-{look['accent']}-{look['pattern']}.png"
    if path.exists():
        return path
    pal = _palette()
    body, accent = np.array(pal[look["body"]]), np.array(pal[look["accent"]])
    u, v = np.meshgrid(np.arange(size), np.arange(size))
    mask = {
        "solid": np.zeros((size, size), bool),
        "stripes": (u // 4) % 2 == 0,
        "rings": (v // 4) % 2 == 0,
        "checker": ((u // 4) + (v // 4)) % 2 == 0,
        "dots": ((u % 8 - 4) ** 2 + (v % 8 - 4) ** 2) < 5,
    }[look["pattern"]]
    img = np.where(mask[..., None], accent, body)
    iio.imwrite(path, (img * 255).astype(np.uint8))
    return path
