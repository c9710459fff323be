"""Where a skill's stage was, frame by frame, under the two stage rules (the thirty-eighth session).

Run from the repository root, on records of ``docs/results/stop_rules.py record`` (whole trials,
never stopped; per frame the stage the skill was in, its classifiers' readings, which stages
truly held and the simulator's verdict)::

    python docs/results/thirty-eighth-session/stage_moves.py ADVANCE.jsonl[,...] RECHECK.jsonl[,...]

For each rule's trials: how many the paper's stop rule wins (the last stage's classifier firing
once; the skill's own YAML rule is read by ``stop_rules.py why``), in how many the skill was ever
on a later stage while its first stage did not truly hold (a stage taken on a misfire, or held
on after its condition was lost), the share of frames so spent, in how many the stage went back,
and in how many the work was done at some frame.
"""

from __future__ import annotations

import sys
from itertools import pairwise
from pathlib import Path

HERE = Path(__file__).parent
sys.path.insert(0, str(HERE.parent))
from stop_rules import read, stop_frame  # noqa: E402


def summary(paths: list[Path]) -> dict[str, float]:
    trials = [t["frames"] for t in read(paths)]
    frames = sum(len(f) for f in trials)
    astray = [sum(x["k"] > 0 and not x["held"][0] for x in f) for f in trials]
    return {
        "trials": len(trials),
        "won (paper's stop)": sum(f[stop_frame(f, False, 1)]["truth"] for f in trials),
        "done at some frame": sum(any(x["truth"] for x in f) for f in trials),
        "on a later stage, the first not held (trials)": sum(a > 0 for a in astray),
        "... share of all frames": round(sum(astray) / frames, 3),
        "stage went back (trials)": sum(any(b["k"] < a["k"] for a, b in pairwise(f)) for f in trials),
    }


def main(argv: list[str]) -> None:
    arms = {"advance": argv[0], "recheck": argv[1]}
    table = {arm: summary([Path(p) for p in spec.split(",")]) for arm, spec in arms.items()}
    keys = list(next(iter(table.values())))
    print("| | " + " | ".join(arms) + " |\n|---|" + "---|" * len(arms))
    for k in keys:
        print(f"| {k} | " + " | ".join(str(table[a][k]) for a in arms) + " |")


if __name__ == "__main__":
    main(sys.argv[1:])
