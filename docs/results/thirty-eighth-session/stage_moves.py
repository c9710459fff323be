"""Where a skill's stage was, frame by frame, under the two stage rules (the thirty-eighth session).

Run from the repository root, on records of ``docs/results/stop_rules.py record`` (whole trials,
never stopped; per frame the stage the skill was in, its classifiers' readings, which stages
truly held and the simulator's verdict)::

    python docs/results/thirty-eighth-session/stage_moves.py ADVANCE.jsonl[,...] RECHECK.jsonl[,...]

For each rule's trials: how many the paper's stop rule wins (the last stage's classifier firing
once; the skill's own YAML rule is read by ``stop_rules.py why``), in how many the work was done
at some frame, in how many the skill was ever on a later stage while its first stage did not
truly hold (a stage taken on a misfire, or held on after its condition was lost) and the share
of frames so spent, the share of frames on the first stage, in how many the stage went back,
how the skill first left its first stage (its condition truly holding, or a misfire) and which
stage it was in the frame before the work was first done (the thirty-ninth session). Then,
per stage: the trials in which it ever truly held, and its classifier against the truth over
all frames (frames it held, of those the classifier fired on, all frames it fired on, precision).
"""

from __future__ import annotations

import importlib.util
import sys
from collections import Counter
from itertools import pairwise
from pathlib import Path
from typing import Any

HERE = Path(__file__).parent
_spec = importlib.util.spec_from_file_location("stop_rules", HERE.parent / "stop_rules.py")
assert _spec is not None and _spec.loader is not None
_stop_rules = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(_stop_rules)
read, stop_frame = _stop_rules.read, _stop_rules.stop_frame


def summary(trials: list[list[dict[str, Any]]]) -> dict[str, float | str]:
    frames = [x for f in trials for x in f]
    astray = [sum(x["k"] > 0 and not x["held"][0] for x in f) for f in trials]
    left = [next((x for x in f if x["k"] > 0), None) for f in trials]  # the frame it first left stage 0
    return {
        "trials": len(trials),
        "won (paper's stop)": sum(f[stop_frame(f, False, 1)]["truth"] for f in trials),
        "done at some frame": sum(any(x["truth"] for x in f) for f in trials),
        "on a later stage, the first not held (trials)": sum(a > 0 for a in astray),
        "... share of all frames": round(sum(astray) / len(frames), 3),
        "share of frames on the first stage": round(sum(x["k"] == 0 for x in frames) / len(frames), 3),
        "stage went back (trials)": sum(any(b["k"] < a["k"] for a, b in pairwise(f)) for f in trials),
        "first left the first stage: it held": sum(x is not None and bool(x["held"][0]) for x in left),
        "... on a misfire": sum(x is not None and not x["held"][0] for x in left),
        "the stage the frame before the work was first done (trials)": before_done(trials),
    }


def before_done(trials: list[list[dict[str, Any]]]) -> str:
    """Which stage the skill was in the frame before the work was first done, over the trials it was done in."""
    done = [(f, next(i for i, x in enumerate(f) if x["truth"])) for f in trials if any(x["truth"] for x in f)]
    ks = Counter(f[max(i - 1, 0)]["k"] for f, i in done)
    return ", ".join(f"stage {k}: {n}" for k, n in sorted(ks.items())) or "-"


def classifiers(trials: list[list[dict[str, Any]]]) -> dict[str, str]:
    """Per stage: trials it ever held; frames held / fired on those / fired / precision."""
    frames = [x for f in trials for x in f]
    out = {}
    for j in range(len(frames[0]["held"])):
        held = sum(bool(x["held"][j]) for x in frames)
        hit = sum(bool(x["held"][j]) and x["p"][j] > 0.5 for x in frames)
        fired = sum(x["p"][j] > 0.5 for x in frames)
        ever = sum(any(x["held"][j] for x in f) for f in trials)
        out[f"stage {j}"] = f"held in {ever} trials; {held} frames, fired on {hit}; fired {fired}, precision " + (
            f"{hit / fired:.2f}" if fired else "-"
        )
    return out


def main(argv: list[str]) -> None:
    arms = {"advance": argv[0], "recheck": argv[1]}
    trials = {arm: [t["frames"] for t in read([Path(p) for p in spec.split(",")])] for arm, spec in arms.items()}
    for table in ({a: summary(t) for a, t in trials.items()}, {a: classifiers(t) for a, t in trials.items()}):
        keys = list(next(iter(table.values())))
        print("| | " + " | ".join(arms) + " |\n|---|" + "---|" * len(arms))
        for k in keys:
            print(f"| {k} | " + " | ".join(str(table[a][k]) for a in arms) + " |")
        print()


if __name__ == "__main__":
    main(sys.argv[1:])
