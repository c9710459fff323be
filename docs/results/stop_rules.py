"""When should a learned skill stop? Its trials recorded whole, then stop rules replayed on them.

Run from the repository root::

    python docs/results/stop_rules.py record WEIGHTS OUT.jsonl [SPLIT [TRIALS [ROW,ROW... [SEED [MPC_JSON [told]]]]]]
    python docs/results/stop_rules.py rules OUT.jsonl [OUT.jsonl ...]
    python docs/results/stop_rules.py why OUT.jsonl [OUT.jsonl ...]
    python docs/results/stop_rules.py stages OUT.jsonl [OUT.jsonl ...]

``record`` runs each Table 1 row's learned skill (``ember``, fast MPC, the shipped skills/) from
the seeded starts of ``eval skills --seed SEED --objects SPLIT`` (SEED 0 unless given;
MPC_JSON, e.g. '{"advance_frames": 3}', sets MPC settings over the skills' own; each trial in
a world of its own, exactly as ``evaluate_skills`` runs it) for the full 100 steps,
never stopped by its classifier (with ``told``, its stages read from the simulator's truth
instead of its classifiers: ``reward: truth``'s diagnostic), and writes one JSON line per trial: per observed frame
t = 0..100 the stage the skill was in, every stage classifier's probability, which of the
skill's stages truly held and the simulator's verdict on the row's action (the last two read
for this report only). A rerun skips the trials its file already holds.

``rules`` replays stop rules on those records. Until a rule stops a trial, the trial is the
same whatever the rule (the policy does not read it), so the verdict at the frame where a rule
would have stopped it is exactly what ``eval skills`` would have scored with that rule:

- ``paper``: the first frame the last stage's classifier fires (Algorithm 2; Table 1's rule);
- ``in-order``: the same, counted only once the stages' classifiers have led the skill to its
  last stage;
- ``n=2``, ``n=3``, ``n=5``: the last stage's classifier fires on n consecutive frames;
- ``in-order,n=…``: both;
- and two references that no skill can run: ``at-100`` (never stop; the verdict at frame 100)
  and ``any`` (a success at any frame: what a perfect success detector would keep).
"""

from __future__ import annotations

import json
import sys
from collections.abc import Iterable
from pathlib import Path
from typing import Any

import torch

from ember_tamp.evaluation import judge_skill, run_learned, start_action, trial_world
from ember_tamp.learning import checkpoint
from ember_tamp.learning.config import MPCConfig, stop_rule_name
from ember_tamp.learning.policy import believed_frames
from ember_tamp.planning.domain import load_domain
from ember_tamp.skillspec import load_skills
from sim import samplers
from sim.stages import stage_holds
from sim.truth import ground_truth

#: The replayed rules as (in_order, n): paper, in-order, n=2, n=3, n=5, in-order,n=2, in-order,n=3.
RULES: tuple[tuple[bool, int], ...] = ((False, 1), (True, 1), (False, 2), (False, 3), (False, 5), (True, 2), (True, 3))


def record(
    weights: Path,
    out: Path,
    split: str,
    trials: int,
    rows: Iterable[str],
    seed: int = 0,
    mpc: dict[str, Any] | None = None,
    told: bool = False,
) -> None:
    torch.set_num_threads(1)
    model = checkpoint.load(weights)[0]
    skills, domain = load_skills(), load_domain(Path("domain/ember.pddl"))
    done = {(r["row"], r["trial"]) for r in read([out])} if out.exists() else set()
    with out.open("a") as sink:
        for row in rows:
            for i in range(trials):
                if (row, i) not in done:
                    frames = record_trial(model, skills[start_action(row)], domain, row, i, split, seed, mpc, told)
                    line = {"row": row, "trial": i, "split": split, "seed": seed, "frames": frames}
                    sink.write(json.dumps(line) + "\n")
                    sink.flush()
            print(f"{row}: recorded", flush=True)


def record_trial(
    model: Any,
    spec: Any,
    domain: Any,
    row: str,
    i: int,
    split: str,
    seed: int = 0,
    mpc: dict[str, Any] | None = None,
    told: bool = False,
) -> list[dict[str, Any]]:
    """Trial ``i`` of ``row``, as ``evaluate_skills`` runs it but never stopped: per frame, what it believed."""
    frames: list[dict[str, Any]] = []
    with trial_world(row, i, split, seed, tuple(model.cfg.cameras)) as (scene, start, trial):
        action = start.action

        def look(t: int, policy: Any) -> None:
            atoms = ground_truth(scene)
            held = [int(stage_holds(scene, st.when, atoms)) for st in spec.stages]
            truth = judge_skill(domain, action, start.targets, scene)
            frames.append({"k": policy.k, "p": [round(p, 4) for p in policy.probs], "held": held, "truth": truth})

        run_learned(scene, model, spec, "ember", model.cfg.H_test, trial, mpc, False, look, told)
    return frames


def read(paths: Iterable[Path]) -> list[dict[str, Any]]:
    return [json.loads(line) for p in paths for line in p.read_text().splitlines() if line.strip()]


def stop_frame(frames: list[dict[str, Any]], in_order: bool, n: int) -> int:
    """The frame a rule stops at (the last frame if it never does)."""
    at = believed_at(frames, in_order, n)
    return len(frames) - 1 if at is None else at


def believed_at(frames: list[dict[str, Any]], in_order: bool, n: int) -> int | None:
    """The frame at which a rule first says the skill is done (as ``EmberPolicy`` counts it), or None."""
    running = 0
    for t, f in enumerate(frames):
        running = believed_frames(running, f["p"][-1], f["k"] == len(f["p"]) - 1, in_order)
        if running >= n:
            return t
    return None


def rules(paths: list[Path]) -> None:
    trials = read(paths)
    rows = list(dict.fromkeys(t["row"] for t in trials))
    names = [stop_rule_name(n, o) for o, n in RULES] + ["at-100", "any"]
    table: dict[str, list[int]] = {}
    for row in rows:
        mine = [t["frames"] for t in trials if t["row"] == row]
        counts = [sum(f[stop_frame(f, o, n)]["truth"] for f in mine) for o, n in RULES]
        counts += [sum(f[-1]["truth"] for f in mine), sum(any(x["truth"] for x in f) for f in mine)]
        table[row] = counts
        print(f"{row:32s} of {len(mine):3d}: " + "  ".join(f"{n} {c}" for n, c in zip(names, counts, strict=True)))
    totals = [sum(c[j] for c in table.values()) for j in range(len(names))]
    print(f"{'all rows':32s} of {len(trials):3d}: " + "  ".join(f"{n} {c}" for n, c in zip(names, totals, strict=True)))


def why(paths: list[Path]) -> None:
    """Each row's trials under its skill's own stop rule (its YAML's): won, or lost, and how."""
    skills = load_skills()
    trials = read(paths)
    heads = ("won", "lost: done at a frame, stopped elsewhere", "done at a frame, never believed",
             "never done, stopped by a belief", "never done, never believed")  # fmt: skip
    print("| row | rule | " + " | ".join(heads) + " |\n|---|---|" + "---|" * len(heads))
    totals = [0] * len(heads)
    for row in dict.fromkeys(t["row"] for t in trials):
        mpc = MPCConfig.model_validate(skills[start_action(row)].mpc)  # the YAML's, over MPCConfig's defaults
        n, in_order = mpc.stop_frames, mpc.stop_in_order
        counts = [0] * len(heads)
        for t in (t["frames"] for t in trials if t["row"] == row):
            stopped = believed_at(t, in_order, n) is not None
            if t[stop_frame(t, in_order, n)]["truth"]:
                counts[0] += 1
            elif any(f["truth"] for f in t):  # done at some frame, lost
                counts[1 if stopped else 2] += 1
            else:
                counts[3 if stopped else 4] += 1
        totals = [a + b for a, b in zip(totals, counts, strict=True)]
        print(f"| {row} | {stop_rule_name(n, in_order)} | " + " | ".join(map(str, counts)) + " |")
    print("| all rows | | " + " | ".join(map(str, totals)) + " |")


def moved_on(frame: dict[str, Any], j: int, last: bool) -> bool:
    """Whether, at this frame, the skill had left stage j (for its last stage: believed itself done)."""
    return bool(frame["p"][j] > 0.5 if last else frame["k"] > j)


def stages(paths: list[Path]) -> None:
    """Per row and stage: in how many trials the stage truly held, and its classifier moved the skill on."""
    trials = [t for t in read(paths) if "held" in t["frames"][0]]
    skills = load_skills()
    print("| row | stage | truly held (trials) | its classifier moved on / believed done | ... at a frame it held |")
    print("|---|---|---|---|---|")
    for row in dict.fromkeys(t["row"] for t in trials):
        mine = [t["frames"] for t in trials if t["row"] == row]
        names = [st.name for st in skills[start_action(row)].stages]
        for j, name in enumerate(names):
            last = j == len(names) - 1
            held = sum(any(f["held"][j] for f in fr) for fr in mine)
            moved = [next((i for i, f in enumerate(fr) if moved_on(f, j, last)), None) for fr in mine]
            good = sum(m is not None and bool(fr[m]["held"][j]) for m, fr in zip(moved, mine, strict=True))
            print(f"| {row} | {name} | {held} | {sum(m is not None for m in moved)} | {good} |")


if __name__ == "__main__":
    args = sys.argv[1:]
    if args[:1] == ["record"]:
        record(
            Path(args[1]),
            Path(args[2]),
            args[3] if len(args) > 3 else "val",
            int(args[4]) if len(args) > 4 else 20,
            tuple(args[5].split(",")) if len(args) > 5 else samplers.SKILL_ROWS,
            int(args[6]) if len(args) > 6 else 0,
            json.loads(args[7]) if len(args) > 7 and args[7] != "-" else None,
            args[8:9] == ["told"],
        )
    elif args[:1] == ["rules"]:
        rules([Path(a) for a in args[1:]])
    elif args[:1] == ["why"]:
        why([Path(a) for a in args[1:]])
    elif args[:1] == ["stages"]:
        stages([Path(a) for a in args[1:]])
    else:
        sys.exit(__doc__)
