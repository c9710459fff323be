"""How long a run's grasp trajectories held an item (docs/results.md, "A ninth session").

Run from the repository root::

    python docs/results/grasp_holds.py RUN [FIRST]

For each grasp skill's episodes in RUN's D (from episode ``FIRST`` on): how many held an item
at some step, the longest unbroken hold (steps), how many still held one at the end (the
skill's success), and how often the gripper command changed from one step to the next. It
reads the simulator's truth recorded beside each episode (for evaluation only).
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np

from ember_tamp.learning.dataset import EpisodeStore


def longest(run: np.ndarray) -> int:
    best = cur = 0
    for held in run:
        cur = cur + 1 if held else 0
        best = max(best, cur)
    return best


def main(run: Path, first: int) -> dict[str, dict[str, object]]:
    D = EpisodeStore(run / "data", readonly=True)
    holds: dict[str, list[int]] = {}  # per skill, per episode: its longest hold (0: none)
    ends: dict[str, int] = {}
    flips: dict[str, list[float]] = {}
    for e in D.entries[first:]:
        if not e.skill.startswith("grasp-"):
            continue
        held = np.array(["(grasped robot)" in atoms for atoms in D.record(e.index)["truth"]])
        grip = D.steps(e.index)["actions"][:, 4] >= 0.5
        holds.setdefault(e.skill, []).append(longest(held))
        ends[e.skill] = ends.get(e.skill, 0) + bool(held[-1])
        flips.setdefault(e.skill, []).append(float(np.mean(grip[1:] != grip[:-1])))
    return {
        skill: {
            "episodes": len(h),
            "held_ever": sum(x > 0 for x in h),
            "held_at_end": ends[skill],
            "holds": sorted((x for x in h if x), reverse=True),
            "gripper_flip_rate": round(float(np.mean(flips[skill])), 3),
        }
        for skill, h in holds.items()
    }


if __name__ == "__main__":
    print(json.dumps(main(Path(sys.argv[1]), int(sys.argv[2]) if len(sys.argv) > 2 else 0)))
