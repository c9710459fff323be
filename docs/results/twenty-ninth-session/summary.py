"""The protocol's measures side by side: oracle-task successes and the audit's mean F1 per arm.

Run from the repository root::

    python docs/results/twenty-ninth-session/summary.py DIR

DIR holds ``oracle-tasks-ARM-OBJECTS.jsonl`` (``oracle_tasks.sh``) and
``audit-ARM-OBJECTS-seedN.json`` (``ember-tamp eval grounding --json``) files.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

GOALS = ("organize-desk", "organize-markers", "rearrange")


def main(folder: Path) -> None:
    print("| arm | objects | " + " | ".join(GOALS) + " | all | believed |")
    print("|---|---|" + "---|" * (len(GOALS) + 2))
    for path in sorted(folder.glob("oracle-tasks-*.jsonl")):
        rows = [json.loads(line) for line in path.read_text().splitlines()]
        arm, objects = path.stem.removeprefix("oracle-tasks-").rsplit("-", 1)
        per = [
            f"{sum(r['success'] for r in rows if r['goal'] == g)}/{sum(r['goal'] == g for r in rows)}" for g in GOALS
        ]
        believed = sum(r["believed_success"] for r in rows)
        print(
            f"| {arm} | {objects} | "
            + " | ".join(per)
            + f" | {sum(r['success'] for r in rows)}/{len(rows)} | {believed} |"
        )
    print()
    audits = sorted(folder.glob("audit-*.json"))
    if not audits:
        return
    atoms = list(json.loads(audits[0].read_text())["atoms"])
    print("| audit | states | " + " | ".join(f"`{a}`" for a in atoms) + " | mean |")
    print("|---|---|" + "---|" * (len(atoms) + 1))
    for path in audits:
        d = json.loads(path.read_text())
        f1 = [d["atoms"][a]["f1"] for a in atoms]
        mean = sum(f or 0.0 for f in f1) / len(f1)
        cells = ["—" if f is None else f"{f:.3f}" for f in f1]
        print(f"| {path.stem.removeprefix('audit-')} | {d['states']} | " + " | ".join(cells) + f" | {mean:.3f} |")


if __name__ == "__main__":
    main(Path(sys.argv[1]))
