"""A skill stopped by the grounding heads' reading of its action's effects (the fortieth session).

Run from the repository root::

    python docs/results/fortieth-session/heads_stop.py record WEIGHTS HEADS OUT.jsonl \
        [SPLIT [TRIALS [ROWS|all [SEED [MPC_JSON]]]]]
    python docs/results/fortieth-session/heads_stop.py rules OUT.jsonl [OUT.jsonl ...] [--skills DIR]
    python docs/results/fortieth-session/heads_stop.py thresholds OUT.jsonl [OUT.jsonl ...]

``record`` is ``docs/results/stop_rules.py record`` (each Table 1 row's shipped skill from
``eval skills``' seeded starts, never stopped, for the full 100 steps; per frame the skill's
stage, its stage classifiers' probabilities and the simulator's verdict, the last for this
report only) with one more field per frame: ``heads``, the grounding heads' probability of
every atom of domain/grounding.yaml on the frame the skill has just observed. MPC_JSON, e.g.
'{"gripper_keep": 0.97}', sets MPC settings over the skills' own. A rerun skips the trials its
file already holds.

``rules`` replays stop rules on the records (until a rule stops a trial, the trial is the same
whatever the rule, so the verdict at its frame is what ``eval skills`` would score): ``own``
(the skill's YAML rule, Table 1's: its ``stop_by`` too), ``heads,n=N`` (the action's effects, as the heads read them,
on N frames running), ``either`` (``own`` or ``heads,n=1``, whichever comes first), and the
references ``at-100`` and ``any`` that no skill can run. ``--skills DIR`` reads ``own`` from
another skills folder (the YAML as they were before this session: ``git archive 96ee283 skills |
tar -x -C /tmp/before``, then ``--skills /tmp/before/skills``).
"""

from __future__ import annotations

import importlib.util
import json
import sys
from collections.abc import Iterable
from pathlib import Path
from typing import Any

import torch

from ember_tamp.evaluation import judge_skill, run_learned, start_action, trial_world
from ember_tamp.grounding.grounder import Grounder
from ember_tamp.grounding.registry import GROUNDING_YAML, effect_literals, literal_atom, load_registry
from ember_tamp.learning import checkpoint
from ember_tamp.learning.config import MPCConfig
from ember_tamp.planning.domain import load_domain
from ember_tamp.skillspec import load_skills
from sim import samplers

HERE = Path(__file__).parent
_spec = importlib.util.spec_from_file_location("stop_rules", HERE.parent / "stop_rules.py")
assert _spec is not None and _spec.loader is not None
_stop_rules = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(_stop_rules)
read, believed_at = _stop_rules.read, _stop_rules.believed_at

HEADS_N = (1, 2, 3, 5)


def record(
    weights: Path,
    heads: Path,
    out: Path,
    split: str,
    trials: int,
    rows: Iterable[str],
    seed: int,
    mpc: dict[str, Any] | None = None,
) -> None:
    torch.set_num_threads(1)
    model = checkpoint.load(weights)[0]
    skills, domain = load_skills(), load_domain(Path("domain/ember.pddl"))
    grounder = Grounder.from_checkpoint(weights, domain.sha256, load_registry(GROUNDING_YAML), heads=heads)
    done = {(r["row"], r["trial"]) for r in read([out])} if out.exists() else set()
    with out.open("a") as sink:
        for row in rows:
            for i in range(trials):
                if (row, i) in done:
                    continue
                frames: list[dict[str, Any]] = []
                with trial_world(row, i, split, seed, tuple(model.cfg.cameras)) as (scene, start, trial):

                    def look(t: int, policy: Any, scene: Any = scene, start: Any = start, frames: Any = frames) -> None:
                        readings = grounder.ground(scene.render())  # the frame the skill has just observed
                        frames.append(
                            {
                                "k": policy.k,
                                "p": [round(p, 4) for p in policy.probs],
                                "heads": {r.atom: round(r.p, 4) for r in readings},
                                "truth": judge_skill(domain, start.action, start.targets, scene),
                            }
                        )

                    spec = skills[start_action(row)]
                    never = {"stop_by": "classifier"} | (mpc or {})  # recorded whole: no stop is ever read
                    run_learned(scene, model, spec, "ember", model.cfg.H_test, trial, never, False, look)
                line = {"row": row, "trial": i, "split": split, "seed": seed, "frames": frames}
                sink.write(json.dumps(line) + "\n")
                sink.flush()
            print(f"{row}: recorded", flush=True)


def heads_at(frames: list[dict[str, Any]], effects: list[str], n: int) -> int | None:
    """The first frame at which the heads have read the effects on n frames running, or None.

    ``effects`` are ``registry.effect_literals``, read as ``grounder.effects_reader`` reads them.
    """
    running = 0
    for t, f in enumerate(frames):
        p = min(
            f["heads"][atom] if positive else 1.0 - f["heads"][atom] for atom, positive in map(literal_atom, effects)
        )
        running = running + 1 if p > 0.5 else 0
        if running >= n:
            return t
    return None


def rules(paths: list[Path], skills_dir: Path | None = None) -> None:
    skills = load_skills(skills_dir) if skills_dir is not None else load_skills()
    domain = load_domain(Path("domain/ember.pddl"))
    trials = read(paths)
    names = ["own", *(f"heads,n={n}" for n in HEADS_N), "either", "at-100", "any"]
    print("| row | effects read | " + " | ".join(names) + " |\n|---|---|" + "---|" * len(names))
    totals = [0] * len(names)
    for row in dict.fromkeys(t["row"] for t in trials):
        action = start_action(row)
        mpc = MPCConfig.model_validate(skills[action].mpc)
        effects = effect_literals(domain.actions[action], load_registry(GROUNDING_YAML))
        counts = [0] * len(names)
        mine = [t["frames"] for t in trials if t["row"] == row]
        for f in mine:
            last = len(f) - 1
            by_heads = [heads_at(f, effects, n) for n in HEADS_N]
            own = (
                heads_at(f, effects, mpc.stop_frames)
                if mpc.stop_by == "grounding"
                else believed_at(f, mpc.stop_in_order, mpc.stop_frames)
            )
            either = min((x for x in (own, by_heads[0]) if x is not None), default=None)
            at = [own, *by_heads, either]
            for j, x in enumerate(at):
                counts[j] += f[last if x is None else x]["truth"]
            counts[-2] += f[last]["truth"]
            counts[-1] += any(x["truth"] for x in f)
        totals = [a + b for a, b in zip(totals, counts, strict=True)]
        read_as = ", ".join(effects)
        print(f"| {row} ({len(mine)}) | {read_as} | " + " | ".join(map(str, counts)) + " |")
    print("| all rows | | " + " | ".join(map(str, totals)) + " |")


def thresholds(paths: list[Path], cuts: tuple[float, ...] = (0.5, 0.3, 0.2, 0.1)) -> None:
    """Per grasp skill and threshold: the heads' recall of held frames, their false frames, and trials won.

    The effects read (as ``heads,n=1``) at a threshold other than 0.5: frames where the item is
    truly held (the simulator's verdict) and the heads' smallest probability passes the cut, frames
    where it passes and nothing is held, and the trials a stop at the first such frame wins.
    """
    trials = read(paths)
    print("| skill | threshold | recall of held frames | false frames | won |\n|---|---|---|---|---|")
    for cut in cuts:
        for skill in ("grasp-from-left-drawer", "grasp-from-right-drawer", "grasp-from-desk"):
            mine = [t["frames"] for t in trials if start_action(t["row"]) == skill]
            held = hit = false = won = 0
            for f in mine:
                p = [min(x["heads"]["(in ? robot)"], x["heads"]["(grasped robot)"]) for x in f]
                held += sum(x["truth"] for x in f)
                hit += sum(x["truth"] and q > cut for x, q in zip(f, p, strict=True))
                false += sum(not x["truth"] and q > cut for x, q in zip(f, p, strict=True))
                at = next((i for i, q in enumerate(p) if q > cut), len(f) - 1)
                won += f[at]["truth"]
            if mine:
                recall = f"{hit / held:.2f} ({hit} of {held})" if held else "-"
                print(f"| {skill} | {cut} | {recall} | {false} | {won} of {len(mine)} |")


if __name__ == "__main__":
    args = sys.argv[1:]
    if args[:1] == ["record"]:
        record(
            Path(args[1]),
            Path(args[2]),
            Path(args[3]),
            args[4] if len(args) > 4 else "val",
            int(args[5]) if len(args) > 5 else 20,
            tuple(args[6].split(",")) if len(args) > 6 and args[6] != "all" else samplers.SKILL_ROWS,
            int(args[7]) if len(args) > 7 else 0,
            json.loads(args[8]) if len(args) > 8 else None,
        )
    elif args[:1] == ["thresholds"]:
        thresholds([Path(a) for a in args[1:]])
    elif args[:1] == ["rules"]:
        given = args[1:]
        where = Path(given[given.index("--skills") + 1]) if "--skills" in given else None
        rules([Path(a) for a in given if a != "--skills" and (where is None or Path(a) != where)], where)
    else:
        sys.exit(__doc__)
