"""What each insertion of a run did to the markers already in the holder, from ``run --trace`` records.

Run from the repository root, on traces of ``organize-markers`` runs::

    ember-tamp run --goal goals/organize-markers.pddl --executor oracle --objects test --seed S --json --trace T.jsonl
    python docs/results/thirty-second-session/insertions.py T.jsonl ...

Per run, per insert-marker skill: the markers inserted by the simulator's truth on the step
before the skill and on its last step, and whether the left drawer (where the holder stands) was
open before and not after (the insertion pushed it). Reads the trace's ``truth`` only.
"""

from __future__ import annotations

import itertools
import json
import sys


def insertions(path: str) -> list[str]:
    """One line per insert-marker skill of the run recorded in ``path``."""
    with open(path) as f:
        steps = [r for r in map(json.loads, f) if r["kind"] == "step"]
    lines, before = [], set(steps[0]["truth"]) if steps else set()
    for skill, group in itertools.groupby(steps, key=lambda r: r["skill"]):
        run = list(group)
        after = set(run[-1]["truth"])
        if skill.startswith("(insert-marker"):
            count = [sum(a.startswith("(inserted") for a in s) for s in (before, after)]
            pushed = "(opened left-drawer)" in before and "(opened left-drawer)" not in after
            lines.append(f"{skill}: inserted {count[0]} -> {count[1]}{', the drawer pushed ajar' if pushed else ''}")
        before = after
    return lines


if __name__ == "__main__":
    for trace in sys.argv[1:]:
        print(trace)
        for line in insertions(trace):
            print("  " + line)
