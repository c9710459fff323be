"""The cabinet door after the arm's reset, with the executive's stop (thirty-first session).

Run from the repository root::

    python docs/results/thirty-first-session/door.py

In a fresh scene the oracle opens the cabinet and is stopped the moment the door counts as
open (the executive's stop under the truth's grounding); then the arm's reset runs, the old one
(let go, then home) and the current `oracle.arm_reset`, under `physics.ramp` 1 and 8. Prints
the door's angle where the skill stopped, during the reset and once home (open above 1.58 rad).
"""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np

from sim import oracle, truth
from sim.config import load_config
from sim.scene import DeskScene


def old_reset(scene: DeskScene) -> Iterator[np.ndarray]:
    """The reset before this session: let go of a handle for one step, then home."""
    if scene.grasp is not None and scene.grasp.handle is not None:
        yield np.zeros(5)
    yield from oracle.go_home(scene)


def main() -> None:
    cfg = load_config()
    for ramp in (1, 8):
        with DeskScene(cfg.replace("physics", ramp=ramp)) as s:
            for name, reset in (("old reset", old_reset), ("arm_reset", oracle.arm_reset)):
                s.reset_world()
                oracle.run(
                    s, oracle.open_cabinet(s), max_steps=100, until=lambda: "(opened cabinet)" in truth.ground_truth(s)
                )
                stopped = s.location_q("cabinet")
                angles: list[float] = []

                def record(_: np.ndarray, angles: list[float] = angles) -> None:
                    angles.append(round(s.location_q("cabinet"), 2))

                oracle.run(s, reset(s), max_steps=100, on_step=record)
                print(
                    f"ramp {ramp}, {name}: stopped at {stopped:.2f} rad; "
                    f"during the reset {angles[:12]}; home {s.location_q('cabinet'):.2f}"
                )


if __name__ == "__main__":
    main()
