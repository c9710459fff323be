"""Per skill of a run: how far its trajectories got by the policy's own stage index (docs/results.md).

Run from the repository root::

    python docs/results/stages_reached.py RUN [FIRST]

For every skill's episodes in RUN's D (from episode ``FIRST`` on; 0 by default), how many
ended with the executor working on each stage (the highest stage index it reached, i.e. how
many of the stage classifiers fired in turn), and how many succeeded by the simulator's truth
(the record written beside each episode; evaluation only).
"""

from __future__ import annotations

import sys
from collections import Counter
from pathlib import Path

import numpy as np

from ember_tamp.learning.dataset import EpisodeStore


def main(run: Path, first: int) -> None:
    D = EpisodeStore(run / "data", readonly=True)
    reached: dict[str, Counter[int]] = {}
    true: Counter[str] = Counter()
    for e in D.entries[first:]:
        reached.setdefault(e.skill, Counter())[int(np.max(D.steps(e.index)["stages"]))] += 1
        true[e.skill] += bool(D.record(e.index)["info"].get("true"))
    for skill, counts in reached.items():
        last = dict(sorted(counts.items()))
        print(f"{skill}: {sum(counts.values())} episodes, by last stage {last}, true {true[skill]}")


if __name__ == "__main__":
    main(Path(sys.argv[1]), int(sys.argv[2]) if len(sys.argv) > 2 else 0)
