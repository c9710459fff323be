"""Trial for trial: which outcomes two sets of `--log` records disagree on.

Run from the repository root::

    python docs/results/thirty-third-session/same_trials.py OLD.jsonl[,OLD.jsonl...] NEW.jsonl[,NEW.jsonl...]

Each record is keyed by its method, its row (Table 1) or goal (Table 2) and its trial; printed,
per method and row, the successes in each and every trial whose outcome differs.
"""

from __future__ import annotations

import json
import sys
from collections import defaultdict
from pathlib import Path


def _load(paths: str) -> dict[tuple[str, str, int], bool]:
    out: dict[tuple[str, str, int], bool] = {}
    for path in paths.split(","):
        for line in Path(path).read_text().splitlines():
            r = json.loads(line)
            row = r.get("row") or r.get("goal") or r.get("task", "?")
            out[(r["context"]["method"], str(row).split("@")[0], int(r["trial"]))] = bool(r["result"]["success"])
    return out


def main(old_paths: str, new_paths: str) -> None:
    old, new = _load(old_paths), _load(new_paths)
    rows: dict[tuple[str, str], list[tuple[int, bool, bool]]] = defaultdict(list)
    for key in sorted(old.keys() & new.keys()):
        rows[key[:2]].append((key[2], old[key], new[key]))
    changed = 0
    for (method, row), trials in rows.items():
        differ = [t for t, a, b in trials if a != b]
        changed += len(differ)
        print(
            f"{method:>18} {row:<32} old {sum(a for _, a, _ in trials):>2}/{len(trials)}  "
            f"new {sum(b for _, _, b in trials):>2}/{len(trials)}" + (f"  differ: trials {differ}" if differ else "")
        )
    only = len(old.keys() ^ new.keys())
    print(f"{changed} of {len(old.keys() & new.keys())} trials differ" + (f"; {only} in one set only" if only else ""))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
