"""``ember-tamp bench plan``: what replanning costs with the service, and without it.

The closed-loop executive replans after every skill. With the service, a replan encodes the new
state, searches and validates. The naive way re-parses the files and builds a new engine on
every call. Both are timed from each state along the optimal plan, in the same process; the
cold ``plan`` command is timed as a user runs it, in a fresh process.
"""

from __future__ import annotations

import statistics
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

from ember_tamp.planning.service import PlanningService


def _cold_plan_s(domain: Path, goal: Path, runs: int = 3) -> float:
    times = []
    for _ in range(runs):
        t0 = time.perf_counter()
        subprocess.run(
            [sys.executable, "-m", "ember_tamp", "plan", "--goal", str(goal), "--domain", str(domain), "--json"],
            check=True,
            capture_output=True,
        )
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def run(domain: Path, goal: Path, repeats: int = 20) -> dict[str, Any]:
    """Time replanning from every state along the plan; return the report ``bench plan`` prints."""
    service = PlanningService(domain, goal)
    first = service.plan()
    starts = first.states[:-1]  # the state before each step of the plan

    service_ms: list[float] = []
    for _ in range(repeats):
        for state in starts:
            t0 = time.perf_counter()
            service.plan(state)
            service_ms.append((time.perf_counter() - t0) * 1000)

    naive_ms: list[float] = []
    for state in starts:  # one round: each call costs a full parse
        t0 = time.perf_counter()
        PlanningService(domain, goal).plan(state)
        naive_ms.append((time.perf_counter() - t0) * 1000)

    replan = statistics.median(service_ms)
    naive = statistics.median(naive_ms)
    return {
        "goal": str(goal),
        "states": len(starts),
        "plan_length": first.length,
        "replan_ms_median": round(replan, 3),
        "replan_ms_p95": round(statistics.quantiles(service_ms, n=20)[-1], 3),
        "replan_ms_max": round(max(service_ms), 3),
        "naive_replan_ms_median": round(naive, 3),
        "speedup": round(naive / replan, 1),
        "cold_plan_command_s": round(_cold_plan_s(domain, goal), 3),
    }
