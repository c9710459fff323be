"""How a skill's first stage fared in its own training (docs/results.md, "A twenty-second session").

Run from the repository root::

    python docs/results/reach_stage.py RUN SKILL [SKILLS [PER]]

Over the skill's own trajectories in RUN's D (those after its random-action pretraining;
SKILLS: the folder of skill files it was trained with, default skills/), in blocks of PER
(default 30), it prints how many trajectories had the first stage truly hold at some frame, in
how many the executor left the first stage (its classifier fired: D records the stage the
executor was in at each frame), in how many of those it left on a frame where the stage truly
held, and the true successes. The truth is the record D keeps beside the frames for
evaluation (`truth.json`); the learner never reads it.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from ember_tamp.learning.dataset import EpisodeStore
from ember_tamp.skillspec import load_skills


def main(run: Path, skill: str, skills_dir: Path, per: int) -> None:
    first = load_skills(skills_dir)[skill].stages[0].name
    store = EpisodeStore(run / "data", readonly=True)
    pretrain = json.loads((run / "progress.json").read_text())["_pretrain"]["trajectories"][skill]
    own = [e.index for e in store.entries if e.skill == skill][pretrain:]  # after its random-action episodes
    print(f"{run} {skill}: {len(own)} trajectories of its own; first stage {first!r}")
    print("trajectories | first stage truly held | executor left it | left on a true frame | true successes")
    totals = [0, 0, 0, 0]
    for lo in range(0, len(own), per):
        counts = [0, 0, 0, 0]
        for index in own[lo : lo + per]:
            info = store.record(index)["info"]
            truly = [first in held for held in info["stages"]]
            moved = next((t for t, k in enumerate(store.steps(index)["stages"]) if k > 0), None)
            counts[0] += any(truly)
            counts[1] += moved is not None
            counts[2] += moved is not None and truly[moved]
            counts[3] += bool(info["true"])
        totals = [t + c for t, c in zip(totals, counts, strict=True)]
        print(f"{lo + 1}-{min(lo + per, len(own))} | " + " | ".join(map(str, counts)))
    print("all | " + " | ".join(map(str, totals)))


if __name__ == "__main__":
    a = [*sys.argv[1:], "", ""]
    main(Path(a[0]), a[1], Path(a[2] or "skills"), int(a[3] or 30))
