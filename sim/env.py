"""The desk scene as a gymnasium environment: pixels in, 5-D actions out.

Observations are the configured cameras' 64×64 RGB images, shape (n_cameras, 64, 64, 3),
uint8, and nothing else. Rewards are 0: in EMBER the reward is a learned success classifier,
not the simulator's. The true symbolic state is available only through the explicit
:meth:`EmberDeskEnv.ground_truth` call, for evaluation and example generation.

``reset(options={"skill": "open-left-drawer"})`` starts a skill row of the paper's Table 1,
``options={"task": "rearrange"}`` one of its tasks; ``options={"objects": "test"}`` selects the
object split.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import gymnasium as gym
import numpy as np

from sim import samplers, truth
from sim.scene import DeskScene


class EmberDeskEnv(gym.Env[np.ndarray, np.ndarray]):
    """The Franka desk: two drawers, a cabinet, items; four (by default) 64×64 cameras."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 20}  # noqa: RUF012 (gymnasium's convention)

    def __init__(
        self,
        skill: str | None = "grasp-from-desk/single",
        task: str | None = None,
        objects: str = "train",
        cameras: Sequence[str] | None = None,
        horizon: int = 100,
        render_mode: str | None = "rgb_array",
        gui: bool = False,
        low_poly: bool = True,
    ) -> None:
        self.scene = DeskScene(gui=gui, low_poly=low_poly, cameras=cameras)
        self.skill, self.task, self.objects, self.horizon = skill, task, objects, horizon
        self.render_mode = render_mode
        r = self.scene.cfg.robot
        t, w = r.max_translation_cm, r.max_rotation
        self.action_space = gym.spaces.Box(
            low=np.array([-t, -t, -t, -w, 0.0], dtype=np.float32),
            high=np.array([t, t, t, w, 1.0], dtype=np.float32),
            dtype=np.float32,
        )
        c = self.scene.cfg.cameras
        self.observation_space = gym.spaces.Box(0, 255, (len(self.scene.cameras), c.height, c.width, 3), np.uint8)
        self.start: samplers.Start | None = None
        self._t = 0

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        super().reset(seed=seed)
        options = options or {}
        objects = options.get("objects", self.objects)
        task = options.get("task", self.task if "skill" not in options else None)
        if task is not None:
            self.start = samplers.sample_task(self.scene, task, self.np_random, objects)
        else:
            row = options.get("skill", self.skill)
            if row is None:
                raise ValueError("reset needs a skill row or a task (options={'skill': ...} or {'task': ...})")
            self.start = samplers.sample_skill(self.scene, row, self.np_random, objects)
        self._t = 0
        return self.scene.render(), {"start": self.start.name}

    def step(self, action: np.ndarray) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        self.scene.step(action)
        self._t += 1
        return self.scene.render(), 0.0, False, self._t >= self.horizon, {}

    def render(self) -> np.ndarray:
        return self.scene.render_view()

    def ground_truth(self) -> frozenset[str]:
        """The true atoms (privileged: for evaluation and example generation only)."""
        return truth.ground_truth(self.scene)

    def close(self) -> None:
        self.scene.close()


def register() -> None:
    """Register ``ember-tamp/Desk-v0`` with gymnasium (``gym.make("ember-tamp/Desk-v0")``)."""
    if "ember-tamp/Desk-v0" not in gym.registry:
        gym.register("ember-tamp/Desk-v0", entry_point="sim.env:EmberDeskEnv")
