"""How the grounding read the states Algorithm 2 itself grounded, from ``ember-tamp run --trace`` records.

Run from the repository root::

    python docs/results/grounding_on_runs.py TRACE.jsonl [TRACE.jsonl ...]

A trace records, for every control step, the executive's latest grounding (``p``, each registry
atom's probability; runs with ``--grounding classifiers``) and the simulator's truth after the
step (``truth``). The executive grounds once the arm is home after each skill: this pairs each
such grounding with the truth of the world it read (the arm reset's last step), judges each atom
where the cameras can see it (``belief.visible``, the audit's rule), and prints per atom the
positives, precision, recall and F1 of "holds" (p > 0.5) against the truth.
"""

from __future__ import annotations

import itertools
import json
import sys
from pathlib import Path

import numpy as np

from ember_tamp.grounding.audit import f1
from ember_tamp.grounding.belief import visible


def grounded_frames(trace: Path) -> list[tuple[dict[str, float], frozenset[str]]]:
    """(readings, true location-level atoms) of each grounding after a skill that acted.

    A step's ``p`` is the executive's latest grounding, made before that step, and its ``truth``
    is read after it: the grounding after a skill is the ``p`` of the next skill's first step, of
    the world as the arm reset's last step left it.
    """
    steps = [r for r in map(json.loads, trace.read_text().splitlines()) if r.get("kind") == "step"]
    out = []
    for here, after in itertools.pairwise(steps):
        if here["skill"] == "arm-reset" and after["skill"] != "arm-reset" and after["p"]:
            out.append((after["p"], location_level(here["truth"])))
    return out


def location_level(atoms: list[str]) -> frozenset[str]:
    """Instance atoms to the registry's location-level ones: ``(at marker1 desk)`` → ``(at ? desk)``."""
    out = set()
    for a in atoms:
        words = a.strip("()").split()
        if words[0] in ("at", "in", "inserted"):
            words[1] = "?"
        out.add("(" + " ".join(words) + ")")
    return frozenset(out)


def main(traces: list[Path]) -> None:
    frames = [f for t in traces for f in grounded_frames(t)]
    atoms = sorted({a for p, _ in frames for a in p})
    print(f"{len(frames)} grounded frames from {len(traces)} traces")
    print("| atom | judged | positives | precision | recall | F1 |")
    print("|---|---|---|---|---|---|")
    for atom in atoms:
        judged = [(p[atom] > 0.5, atom in truth) for p, truth in frames if visible(atom, truth)]
        if not judged:
            continue
        fires, holds = (np.array(x, bool) for x in zip(*judged, strict=True))
        tp = int((fires & holds).sum())
        prec = tp / fires.sum() if fires.sum() else float("nan")
        rec = tp / holds.sum() if holds.sum() else float("nan")
        score = f1(fires, holds)
        shown = "—" if score is None else f"{score:.2f}"
        print(f"| `{atom}` | {len(judged)} | {int(holds.sum())} | {prec:.2f} | {rec:.2f} | {shown} |")


if __name__ == "__main__":
    main([Path(a) for a in sys.argv[1:]])
