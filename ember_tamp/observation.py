"""Observations as images: the cameras side by side, 64 px high and 64 px per camera.

This is the layout ``ember-tamp render`` writes, ``ember-tamp examples`` stores, and
``ember-tamp ground`` reads; a user's own camera frames in the same layout work everywhere.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ember_tamp.atomic import write_via
from ember_tamp.errors import BadInput, Problem, nearest_file


def tile(obs: np.ndarray) -> np.ndarray:
    """(n_cameras, H, W, 3) to one (H, n_cameras·W, 3) image, cameras left to right."""
    n, h, w, c = obs.shape
    return np.ascontiguousarray(obs.transpose(1, 0, 2, 3).reshape(h, n * w, c))


def untile(image: np.ndarray, n_cameras: int) -> np.ndarray:
    """One (H, n·W, 3) image back to (n, H, W, 3)."""
    h, total, c = image.shape
    w = total // n_cameras
    return np.ascontiguousarray(image.reshape(h, n_cameras, w, c).transpose(1, 0, 2, 3))


def write_image(path: Path, image: np.ndarray) -> None:
    """Write a PNG atomically (a crash never leaves a half-written file under ``path``)."""
    import imageio.v3 as iio

    write_via(path, lambda tmp: iio.imwrite(tmp, image, extension=".png"), suffix=".png")


def read_frame(path: Path, n_cameras: int, size: int = 64) -> tuple[np.ndarray, list[str]]:
    """Read a tiled frame; return (n_cameras, size, size, 3) uint8 and notes on any conversion.

    Raises:
        BadInput: the file is missing, empty, truncated or not an image, has an unsupported
            mode, or is not ``size`` × ``n_cameras · size`` pixels.

    """
    from PIL import Image, UnidentifiedImageError

    if not path.exists():
        raise BadInput(Problem("no such image file", path, hint=nearest_file(path)))
    if path.is_dir() or path.stat().st_size == 0:
        raise BadInput(
            Problem(
                "expected a PNG image, found an empty file"
                if not path.is_dir()
                else "expected a PNG image, found a directory",
                path,
            )
        )
    notes: list[str] = []
    try:
        with Image.open(path) as opened:
            opened.load()
            mode = opened.mode
            if mode in {"I;16", "I;16B", "I;16L", "I", "F"}:
                raise BadInput(Problem(f"unsupported image mode {mode} (16-bit or float); expected 8-bit RGB", path))
            img: Image.Image = opened
            if mode != "RGB":
                notes.append(f"converted {mode} to RGB")
                img = opened.convert("RGBA").convert("RGB") if mode in {"P", "LA", "RGBA"} else opened.convert("RGB")
            array = np.asarray(img, dtype=np.uint8)
    except UnidentifiedImageError:
        raise BadInput(Problem("not an image file: expected a PNG of the cameras side by side", path)) from None
    except (OSError, SyntaxError) as e:
        raise BadInput(Problem(f"the image is truncated or corrupt ({e})", path)) from None
    want = (size, n_cameras * size)
    if array.shape[:2] != want:
        raise BadInput(
            Problem(
                f"the image is {array.shape[1]}×{array.shape[0]} px; expected {want[1]}×{want[0]} "
                f"({n_cameras} cameras of {size}×{size} side by side)",
                path,
            )
        )
    return untile(array, n_cameras), notes
