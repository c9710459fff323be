"""The grounding audit on the robot's own frames: the shipped grounding read on training runs' D.

Run from the repository root::

    python docs/results/forty-first-session/audit_on_d.py OUT.md [--heads HEADS] RUN:SKILL [RUN:SKILL ...]

The audit of docs/results.md ("The grounding audit", `ember-tamp eval grounding`) reads held-out
states of scripted runs (the start, middle and end of each row's solution, and task starts). Here
the same grounder (the shipped weights' classifiers and the shipped grounding heads, as the
planner loads them) and the same per-atom count (`audit.audit`: an atom judged where the cameras
can see what decides it) read every fourth frame of SKILL's own trajectories in RUN's D
(`audit.from_run`, as `ember-tamp eval grounding --run RUN --skill SKILL` reads one run; the
random-action ones and the MPC ones), where the robot's own exploration put the world, against
D's record of the true atoms (the simulator's, read for this report only). OUT gets a table per
run and one pooled; an atom neither true nor read on any frame of a run is left out of its table.
HEADS: other grounding heads than the shipped ones (``refit_on_d.py``'s).
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

import torch

from ember_tamp.grounding import audit
from ember_tamp.grounding.grounder import Grounder
from ember_tamp.grounding.registry import load_registry
from ember_tamp.planning.domain import load_domain

EVERY = 4


def table(result: dict[str, Any], title: str) -> list[str]:
    """Per atom judged: positives, the frames it was missed on and read on falsely, and F1 (None: neither)."""
    lines = [
        f"**{title}** ({result['states']} frames)",
        "",
        "| atom | positives / judged | missed | false alarms | F1 (P / R) |",
    ]
    lines.append("|---|---|---|---|---|")
    for atom, a in result["atoms"].items():
        missed = sum(1 for e in result["errors"] if e["atom"] == atom and e["truth"])
        false = sum(1 for e in result["errors"] if e["atom"] == atom and not e["truth"])
        if not a["judged"] or not (a["positives"] or false):
            continue
        f1 = f"{a['f1']:.2f} ({a['precision']:.2f} / {a['recall']:.2f})" if a["positives"] else "—"
        lines.append(f"| `{atom}` | {a['positives']}/{a['judged']} | {missed} | {false} | {f1} |")
    return [*lines, ""]


def main(out: Path, specs: list[str], heads: Path) -> None:
    torch.set_num_threads(1)
    domain = load_domain(Path("domain/ember.pddl"))
    grounder = Grounder.from_checkpoint(Path("weights/ember.safetensors"), domain.sha256, load_registry(), heads=heads)
    lines, pooled = [], []
    for spec in specs:
        run, skill = spec.split(":")
        s = audit.from_run(Path(run), grounder.cameras, skill, EVERY)
        pooled += s
        lines += table(audit.audit(grounder, s), f"{skill}, {run}")
    lines = table(audit.audit(grounder, pooled), "all the runs' frames together") + lines
    out.write_text("\n".join(lines))
    print("\n".join(lines))


if __name__ == "__main__":
    args = sys.argv[2:]
    heads = Path("weights/grounding.safetensors")
    if args[:1] == ["--heads"]:
        heads, args = Path(args[1]), args[2:]
    main(Path(sys.argv[1]), args, heads)
