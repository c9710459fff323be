"""Table 2's logs summed up: per method and goal, successes, goals believed reached, steps, how runs ended.

Usage: ``python docs/results/forty-sixth-session/task_summary.py docs/results/forty-sixth-session/tasks-*.jsonl``
"""

from __future__ import annotations

import json
import sys
from collections import Counter, defaultdict
from pathlib import Path


def main(logs: list[str]) -> None:
    runs: dict[tuple[str, str], list[dict]] = defaultdict(list)
    for log in logs:
        for line in Path(log).read_text().splitlines():
            r = json.loads(line)
            runs[r["context"]["method"], r["row"].split("@")[0]].append(r["result"])
    head = (
        "method",
        "goal",
        "successes",
        "believed reached",
        "steps, median (range)",
        "ended stuck",
        "a location left ajar",
    )
    print("| " + " | ".join(head) + " |")
    print("|---|---|---|---|---|---|---|")
    for (method, goal), results in sorted(runs.items()):
        steps = sorted(r["steps"] for r in results)
        ends = Counter(e.split(":")[0] for r in results for e in r["events"])
        print(
            f"| {method} | {goal} | {sum(r['success'] for r in results)}/{len(results)} | "
            f"{sum(r['believed'] for r in results)} | {steps[len(steps) // 2]} ({steps[0]}-{steps[-1]}) | "
            f"{ends['stuck']} | {ends['left ajar']} |"
        )


if __name__ == "__main__":
    main(sys.argv[1:])
