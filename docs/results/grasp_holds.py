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
    out: dict[str, dict[str, object]] = {}
    for e in D.entries[first:]:
        if not e.skill.startswith("grasp-"):
            continue
        held = np.array(["(grasped robot)" in atoms for atoms in D.record(e.index)["truth"]])
        grip = D.steps(e.index)["actions"][:, 4] >= 0.5
        row = out.setdefault(e.skill, {"episodes": 0, "held_ever": 0, "held_at_end": 0, "holds": [], "flips": []})
        row["episodes"] += 1  # type: ignore[operator]
        row["held_ever"] += bool(held.any())  # type: ignore[operator]
        row["held_at_end"] += bool(held[-1])  # type: ignore[operator]
        if held.any():
            row["holds"].append(longest(held))  # type: ignore[union-attr]
        row["flips"].append(float(np.mean(grip[1:] != grip[:-1])))  # type: ignore[union-attr]
    for row in out.values():
        row["holds"] = sorted(row["holds"], reverse=True)  # type: ignore[call-overload]
        row["gripper_flip_rate"] = round(float(np.mean(row.pop("flips"))), 3)  # type: ignore[call-overload]
    return out


if __name__ == "__main__":
    print(json.dumps(main(Path(sys.argv[1]), int(sys.argv[2]) if len(sys.argv) > 2 else 0)))
