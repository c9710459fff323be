"""What a close-cabinet training run's own trajectories did, by the simulator's record (protocol.md).

Run from the repository root: ``python docs/results/forty-second-session/train_records.py RUN...``.
Per run, over the skill phase's trajectories (``progress.json``): how many the truth shut at
their end, how many the classifier believed shut, how many pushed the door forward of the
opened line at some frame (a frame of D's truth record without ``(opened cabinet)``), for each
stage the trajectories in which the simulator's stage conditions held at some frame (D's
``info.stages``; the reaching stage split into trajectories in which it held at the first frame, begun at
the site, and those that reached it later), and, under ``reward: grounding``, how many the heads read done.
D's record of the truth is for diagnosis only; the learner never reads it.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from ember_tamp.learning.dataset import EpisodeStore

SKILL = "close-cabinet"


def main(runs: list[Path]) -> None:
    for run in runs:
        progress = json.loads((run / "progress.json").read_text())[SKILL]
        n = progress["trajectories"]
        data = EpisodeStore(run / "data", readonly=True)
        own = [e.index for e in data.entries if e.skill == SKILL][-n:]  # after the random-action ones
        records = [data.record(i) for i in own]
        pushed = sum(any("(opened cabinet)" not in atoms for atoms in r["truth"]) for r in records)
        reached: dict[str, int] = {}
        for r in records:
            for name in {s for frame in r["info"]["stages"] for s in frame}:
                reached[str(name)] = reached.get(str(name), 0) + 1
        # The reaching stage held at the first frame: begun at the site; held later only: reached from farther.
        at_start = sum("reach" in r["info"]["stages"][0] for r in records)
        later = sum(
            "reach" not in r["info"]["stages"][0] and any("reach" in f for f in r["info"]["stages"]) for r in records
        )
        line = (
            f"{run.name}: {n} trajectories; shut (truth) {sum(progress['truth'])}, believed "
            f"{sum(progress['classifier'])}, pushed forward of the opened line {pushed}; "
            f"stages held at some frame {dict(sorted(reached.items())) or '{}'}; reach held at the first frame "
            f"{at_start}, first held later {later}"
        )
        if "heads" in progress:
            line += f"; the heads' reward fired in {sum(progress['heads'])}"
        print(line)


if __name__ == "__main__":
    main([Path(a) for a in sys.argv[1:]])
