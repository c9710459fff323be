"""``--video``: the cameras tiled under a larger view of the scene, with what the robot is doing.

Each frame shows the scene view, the observation's cameras (each 64×64, drawn at 2×), and a
panel with the current skill and stage, the plan's progress and the predicate probabilities.
MP4 through imageio-ffmpeg when it is installed (``pip install imageio-ffmpeg``), else GIF.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
from PIL import Image, ImageDraw


def ffmpeg_available() -> bool:
    try:
        import imageio_ffmpeg  # noqa: F401
    except ImportError:
        return False
    return True


class VideoWriter:
    """Collects frames and writes them at the end (MP4, or GIF without ffmpeg)."""

    def __init__(self, path: Path, every: int = 2, fps: int = 10) -> None:
        self.path = path if path.suffix == ".gif" or ffmpeg_available() else path.with_suffix(".gif")
        self.every, self.fps = every, fps
        self.frames: list[np.ndarray] = []

    def add(self, scene: Any, record: dict[str, Any], progress: str) -> None:
        if record["t"] % self.every:
            return
        view = scene.render_view()
        cams = scene.render()
        strip = np.concatenate([np.kron(c, np.ones((2, 2, 1), np.uint8)) for c in cams], axis=1)
        panel = Image.new("RGB", (max(strip.shape[1] - view.shape[1], 200), view.shape[0]), (250, 250, 250))
        draw = ImageDraw.Draw(panel)
        lines = [
            f"t = {record['t']}",
            f"skill: {record['skill']}",
            f"stage: {record.get('stage') or '-'}",
            progress,
            "",
        ]
        lines += [f"{p:.2f}  {atom}" for atom, p in sorted(record.get("p", {}).items(), key=lambda kv: -kv[1])[:10]]
        for i, line in enumerate(lines):
            draw.text((6, 6 + 14 * i), line, fill=(20, 20, 20))
        top = np.concatenate([view, np.asarray(panel)], axis=1)
        width = max(top.shape[1], strip.shape[1])
        pad = lambda a: np.pad(a, ((0, 0), (0, width - a.shape[1]), (0, 0)), constant_values=255)  # noqa: E731
        self.frames.append(np.concatenate([pad(top), pad(strip)], axis=0))

    def close(self) -> Path:
        import imageio.v2 as imageio

        self.path.parent.mkdir(parents=True, exist_ok=True)
        frames: Any = self.frames
        if self.path.suffix == ".gif":
            imageio.mimsave(self.path, frames, duration=1 / self.fps, loop=0)
        else:
            writer: Any = imageio.get_writer(self.path, fps=self.fps, macro_block_size=8)
            with writer:
                for f in frames:
                    writer.append_data(f)
        return self.path
