"""Tally first_miss.py's records: per goal, successes, and after which skill the belief first parted.

python docs/results/forty-eighth-session/first_miss_summary.py RECORD.jsonl [RECORD.jsonl ...]
"""

import collections
import json
import sys

GOALS = ("organize-desk", "organize-markers", "rearrange")
for path in sys.argv[1:]:
    with open(path) as fh:
        rows = [json.loads(line) for line in fh]
    print(f"## {path}: {sum(r['success'] for r in rows)}/{len(rows)}")
    for goal in GOALS:
        mine = [r for r in rows if r["goal"] == goal]
        where = collections.Counter(
            (r["misses"][0]["after"].strip("()").split()[0] if r["misses"] else "never parted")
            for r in mine
            if not r["success"]
        )
        print(
            f"- {goal}: {sum(r['success'] for r in mine)}/{len(mine)}; failures, where the belief first parted: "
            + (", ".join(f"{k} {v}" for k, v in where.most_common()) or "none")
        )
