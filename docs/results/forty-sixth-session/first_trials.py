"""Each row's first N trials in a log against the figure a results file carries (this session's check).

    python docs/results/forty-sixth-session/first_trials.py LOG.jsonl[,LOG2...] RESULTS.json N

A trial's start and outcome depend on its seed alone, so the first N trials of a row measured at
20 are the N trials the table carried, on the same weights and in the same world: their
successes must equal the carried figure. Prints one line per (method, row) and the differences.
"""

from __future__ import annotations

import json
import sys
from collections import defaultdict
from pathlib import Path


def main(logs: str, results: str, first: int) -> None:
    carried = json.loads(Path(results).read_text())
    ok: dict[tuple[str, str], list[bool]] = defaultdict(list)
    for log in logs.split(","):
        for line in Path(log).read_text().splitlines():
            r = json.loads(line)
            if r["trial"] < first:
                ok[r["context"]["method"], r["row"].split("@")[0]].append(bool(r["result"]["success"]))
    differ = 0
    for (method, row), outcomes in sorted(ok.items()):
        was = carried.get(method, {}).get(row)
        now = sum(outcomes)
        same = was is not None and was["trials"] == first and was["successes"] == now and len(outcomes) == first
        differ += not same
        shown = "-" if was is None else f"{was['successes']}/{was['trials']}"
        flag = "" if same else "  DIFFERS"
        print(f"{method:20s} {row:32s} first {len(outcomes):2d}: {now:2d}   carried {shown:6s} {flag}")
    print(f"{len(ok)} rows, {differ} differ")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], int(sys.argv[3]))
