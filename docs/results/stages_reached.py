"""Per skill of a run: how far its trajectories got by the policy's own stage index (docs/results.md).

Run from the repository root::

    python docs/results/stages_reached.py RUN [FIRST]

For every skill's episodes in RUN's D (from episode ``FIRST`` on; 0 by default), how many
ended with the executor working on each stage (the highest stage index it reached, i.e. how
many of the stage classifiers fired in turn), how many succeeded by the simulator's truth
(the record written beside each episode; evaluation only), and, by the same record, in how
many each of the skill's stages truly held on some frame (``held``; episodes recorded before the
frames' stages were, show none).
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
    held: dict[str, Counter[str]] = {}
    for e in D.entries[first:]:
        reached.setdefault(e.skill, Counter())[int(np.max(D.steps(e.index)["stages"]))] += 1
        info = D.record(e.index)["info"]
        true[e.skill] += bool(info.get("true"))
        held.setdefault(e.skill, Counter()).update({s for frame in info.get("stages", []) for s in frame})
    for skill, counts in reached.items():
        last = dict(sorted(counts.items()))
        print(
            f"{skill}: {sum(counts.values())} episodes, by last stage {last}, "
            f"true {true[skill]}, held {dict(held[skill])}"
        )


if __name__ == "__main__":
    main(Path(sys.argv[1]), int(sys.argv[2]) if len(sys.argv) > 2 else 0)
