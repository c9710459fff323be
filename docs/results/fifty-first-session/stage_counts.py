"""Per run of insert-marker: in how many of its trajectories each stage truly held (the fifty-first session).

Reads the simulator's record of D's skill trajectories (the random-action episodes of the shared
pretraining, written first, are left out) (``truth.json``: which of the skill's stages truly held at each
frame; for evaluation only, the learner never opens it), in blocks of 60 trajectories (the
curriculum's phases), and the insertions: truly, believed by the last stage's classifier, and both.
Run from the repository root:
    python docs/results/fifty-first-session/stage_counts.py runs/s56/IL0 [runs/s56/IL1 ...]
"""

from __future__ import annotations

import json
import sys
from collections import Counter
from pathlib import Path

BLOCK = 60


def main(runs: list[str]) -> None:
    for run in runs:
        data = Path(run) / "data"
        lines = [json.loads(s) for s in (data / "manifest.jsonl").read_text().splitlines() if s.strip()]
        progress = json.loads((Path(run) / "progress.json").read_text())
        random_episodes = sum(progress["_pretrain"]["trajectories"].values())
        episodes = [e for e in lines if e["skill"] == "insert-marker" and e["index"] >= random_episodes]
        blocks: dict[int, Counter[str]] = {}
        for k, e in enumerate(episodes):
            info = json.loads((data / f"{e['index']:06d}" / "truth.json").read_text())["info"]
            held = {s for frame in info["stages"] for s in frame}
            c = blocks.setdefault(k // BLOCK, Counter())
            c["trajectories"] += 1
            c.update(held)
            c["inserted (truth)"] += bool(info["true"])
            c["inserted (believed)"] += bool(info["believed"])
            c["believed and true"] += bool(info["believed"]) and bool(info["true"])
        print(run)
        for b, c in sorted(blocks.items()):
            counts = ", ".join(f"{k} {v}" for k, v in c.items())
            print(f"  trajectories {b * BLOCK + 1}-{b * BLOCK + c['trajectories']}: {counts}")


if __name__ == "__main__":
    main(sys.argv[1:])
