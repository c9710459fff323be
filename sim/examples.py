"""Example images of success for each stage of a skill, rendered from the simulator.

The paper's person photographs 100-200 successes per stage. Here the simulator stands in: the
skill's oracle runs from seeded starts (the skill's rows), and a frame becomes an example of a
stage when that stage's ``when`` conditions hold (privileged sampling).

With ``wander`` > 0 the final stage's examples also show the arm elsewhere: a person
photographs a success with the robot wherever it happens to be, not only in the pose where the
skill ended. After the oracle, the arm then makes up to ``wander`` uniformly random moves of
the robot's action box (the gripper kept as the oracle left it), and every frame in which the
final stage still holds (the drawer still shut, the object still held) is a candidate for that
stage as well. Intermediate stages are about where the gripper is, so they keep the oracle's
frames only. The shipped weights were trained on examples without it (``wander`` = 0); the
second training of docs/journal.md used 30.

With ``scatter`` > 0, up to that many of the final stage's examples are photographed in the
states the robot itself visits while it learns rather than at the end of a skill: each comes
from the start of a skill row drawn at random from all of them (as D pools every skill), after
up to 50 uniformly random actions (the gripper too, as in the random-action data), whenever the
final stage's conditions hold there (at most two from one roll-out, at most ``20 · scatter``
roll-outs). The oracle's frames fill the rest. A stage whose success random motion seldom
reaches (an object held) gets few such frames and keeps the oracle's.

With ``staged`` > 0, up to that many of each stage's examples are photographed in the states
the skill's *own* training trajectories visit: each roll-out starts from one of the skill's
rows' starts, the arm moved to the skill's site first half of the time (as ``reset_start``
does in training), then takes up to 50 uniformly random actions (the gripper too). Every
stage keeps up to two of the roll-out's frames in which it holds by itself (source ``own``:
the gripper at the handle, a drawer pushed shut with the arm at its front). Where the final
stage is about a drawer or the door alone (``shut LOC``, ``holds (opened LOC)``) and the
roll-out did not reach it, the person then stages the success: slides the drawer shut or open
(swings the door) with the arm left where it is, and takes the photograph unless the arm would
be inside the furniture (source ``staged``). Where a stage is an item held (the grasps'
final stage, or a middle one), the person hands one of the start's items into the robot's
fingers where the arm is, and photographs it for each such stage that then holds (source
``staged``). The oracle's frames fill what is left. Of the generated example sets this is the
one drawn like the robot's own frames of the skill (docs/journal.md, "A fourth training").

Frames are the camera observation tiled side by side, as ``ember-tamp render`` writes it, so a
folder of a user's own photographs in that layout is read the same way.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path

import numpy as np

from ember_tamp.observation import tile, write_image
from ember_tamp.skillspec import SkillSpec
from sim import oracle, samplers, stages
from sim.scene import DeskScene

PER_EPISODE = 2  # at most this many frames of one stage from one episode, for variety


def generate(
    spec: SkillSpec,
    count: int,
    scene: DeskScene,
    split: str = "train",
    seed: int = 0,
    progress: Callable[[dict[str, int]], None] | None = None,
    max_episodes: int | None = None,
    wander: int = 0,
    scatter: int = 0,
    staged: int = 0,
) -> dict[str, int]:
    """Write ``count`` examples per stage of ``spec``; return how many each stage got."""
    rng = np.random.default_rng(seed)
    frames: dict[str, list[tuple[np.ndarray, str]]] = {s.name: [] for s in spec.stages}  # (obs, source)
    final = spec.stages[-1]
    if staged:
        frames.update(_staged(spec, min(staged, count), scene, split, np.random.default_rng([seed, 2])))
    if scatter:
        room = min(scatter, count - len(frames[final.name]))
        frames[final.name] += _scattered(spec, room, scene, split, np.random.default_rng([seed, 1]))
    episodes = 0
    limit = max_episodes if max_episodes is not None else 20 * count
    while any(len(v) < count for v in frames.values()) and episodes < limit:
        row = spec.rows[episodes % len(spec.rows)]
        start = samplers.sample_skill(scene, row, rng, split)
        seen: dict[str, list[tuple[np.ndarray, str]]] = {s.name: [] for s in spec.stages}

        def look(_: np.ndarray, seen: dict[str, list[tuple[np.ndarray, str]]] = seen) -> None:
            for stage in spec.stages:
                if len(frames[stage.name]) < count and stages.stage_holds(scene, stage.when):
                    seen[stage.name].append((scene.render(), "oracle"))

        oracle.run(scene, oracle.ORACLES[spec.action](scene, start.targets), 100, on_step=look)
        for _ in range(wander if len(frames[final.name]) < count else 0):
            scene.step(_wander_action(rng, scene))
            if not stages.stage_holds(scene, final.when):
                break
            seen[final.name].append((scene.render(), "wander"))
        for name, candidates in seen.items():
            if candidates:
                picks = rng.choice(len(candidates), size=min(PER_EPISODE, len(candidates)), replace=False)
                frames[name].extend(candidates[int(i)] for i in sorted(picks))
        episodes += 1
        if progress is not None:
            progress({k: min(len(v), count) for k, v in frames.items()})
    counts = {}
    for stage in spec.stages:
        out = spec.examples_dir(stage.name)
        out.mkdir(parents=True, exist_ok=True)
        for old in out.glob("*.png"):
            old.unlink()
        kept = frames[stage.name][:count]
        for i, (obs, _) in enumerate(kept):
            write_image(out / f"{i:04d}.png", tile(obs))
        sources = {src: sum(1 for _, s in kept if s == src) for src in ("oracle", "wander", "scatter", "own", "staged")}
        meta = {
            "cameras": list(scene.cameras),
            "split": split,
            "seed": seed,
            "wander": wander,
            "scatter": scatter,
            "staged": staged,
            "sources": sources,
        }
        (out / "cameras.json").write_text(json.dumps(meta))
        counts[stage.name] = len(kept)
    return counts


def _scattered(
    spec: SkillSpec, n: int, scene: DeskScene, split: str, rng: np.random.Generator
) -> list[tuple[np.ndarray, str]]:
    """Up to ``n`` frames, from random-action roll-outs of any skill's start, where the final stage holds."""
    final = spec.stages[-1]
    out: list[tuple[np.ndarray, str]] = []
    for _ in range(20 * n):
        if len(out) >= n:
            break
        row = samplers.SKILL_ROWS[int(rng.integers(len(samplers.SKILL_ROWS)))]
        samplers.sample_skill(scene, row, rng, split)
        candidates = []
        for _ in range(int(rng.integers(1, 51))):
            action = _wander_action(rng, scene)
            action[4] = float(rng.integers(2))  # the random-action data's gripper: open or closed at random
            scene.step(action)
            if stages.stage_holds(scene, final.when):
                candidates.append(scene.render())
        if candidates:
            picks = rng.choice(len(candidates), size=min(PER_EPISODE, len(candidates), n - len(out)), replace=False)
            out.extend((candidates[int(i)], "scatter") for i in sorted(picks))
    return out


def _staged(
    spec: SkillSpec, n: int, scene: DeskScene, split: str, rng: np.random.Generator
) -> dict[str, list[tuple[np.ndarray, str]]]:
    """Up to ``n`` frames per stage from random-action roll-outs of the skill's own starts.

    Every stage takes, from each roll-out, up to ``PER_EPISODE`` of the frames in which it
    holds by itself (source ``own``); a final stage about a drawer or the door alone that the
    roll-out did not reach is staged at its end (source ``staged``), and so is any stage that
    is an item held (``HANDABLE``) and that the roll-out did not reach: one of the start's items
    is handed into the fingers where the arm is (``DeskScene.hand_over``), and the photograph
    counts for each such stage that then holds (a final stage that needs it lifted, only when
    it is). At most ``2 · n`` roll-outs.
    """
    from sim import resets

    final = spec.stages[-1]
    settable = _settable(final.when)
    handable = [st for st in spec.stages if set(st.when) <= HANDABLE]
    out: dict[str, list[tuple[np.ndarray, str]]] = {s.name: [] for s in spec.stages}
    for _ in range(2 * n):
        if all(len(v) >= n for v in out.values()):
            break
        start = samplers.sample_skill(scene, spec.rows[int(rng.integers(len(spec.rows)))], rng, split)
        if rng.random() < 0.5:
            oracle.run(scene, resets.approach(scene, spec.action, start.targets, rng), 80)
        natural: dict[str, list[np.ndarray]] = {s.name: [] for s in spec.stages}
        for step in range(int(rng.integers(0, 51)) + 1):
            if step:
                action = _wander_action(rng, scene)
                action[4] = float(rng.integers(2))
                scene.step(action)
            wanted = [st for st in spec.stages if len(out[st.name]) < n and stages.stage_holds(scene, st.when)]
            if wanted:
                obs = scene.render()
                for st in wanted:
                    natural[st.name].append(obs)
        for name, found in natural.items():
            if found:
                picks = rng.choice(len(found), size=min(PER_EPISODE, len(found), n - len(out[name])), replace=False)
                out[name].extend((found[int(i)], "own") for i in sorted(picks))
        if settable:
            if natural[final.name] or len(out[final.name]) >= n:
                continue
            for location, want in settable:
                scene.set_location(location, _success_q(scene, location, want, rng))
            if not scene.arm_in_furniture() and stages.stage_holds(scene, final.when):
                out[final.name].append((scene.render(), "staged"))
            continue
        lacking = [st for st in handable if not natural[st.name] and len(out[st.name]) < n]
        if not (lacking and start.targets and scene.hand_over(str(rng.choice(list(start.targets))))):
            continue
        if not scene.arm_in_furniture():
            shown = [st for st in lacking if stages.stage_holds(scene, st.when)]
            if shown:
                obs = scene.render()
                for st in shown:
                    out[st.name].append((obs, "staged"))
    return out


HANDABLE = {"holds (in ? robot)", "holds (grasped robot)", "lifted"}
"""A stage that is an item held (and lifted) alone: a person can stage it by handing one over."""


def _settable(when: tuple[str, ...]) -> list[tuple[str, str]]:
    """``(location, "shut" | "opened")`` for each line, if every line is about a drawer or the door alone; else []."""
    found = []
    for line in when:
        head, _, arg = line.partition(" ")
        loc = arg.removeprefix("(opened ").removesuffix(")")
        if head == "shut" and " " not in arg:
            found.append((arg, "shut"))
        elif head in ("holds", "not") and arg.startswith("(opened ") and " " not in loc:
            found.append((loc, "opened" if head == "holds" else "shut"))
        else:
            return []
    return found


def _success_q(scene: DeskScene, location: str, want: str, rng: np.random.Generator) -> float:
    """A slide (or door angle) well inside the range where the location reads shut, or open."""
    cfg = scene.cfg
    part = cfg.cabinet.door if location == "cabinet" else cfg.chest.drawer
    full = cfg.cabinet.door.max_angle if location == "cabinet" else cfg.chest.drawer.travel
    if want == "shut":
        return float(rng.uniform(0.0, 0.6 * part.shut_below))
    return float(rng.uniform(part.opened_above + 0.2 * (full - part.opened_above), full))


def _wander_action(rng: np.random.Generator, scene: DeskScene) -> np.ndarray:
    """A uniformly random move within the scene's per-step bounds, the gripper kept as it is."""
    r = scene.cfg.robot
    translation = rng.uniform(-r.max_translation_cm, r.max_translation_cm, size=3)
    rotation = rng.uniform(-r.max_rotation, r.max_rotation)
    return np.array([*translation, rotation, scene.gripper], np.float32)


def load_examples(folder: Path, n_cameras: int) -> np.ndarray:
    """Every example image of one stage folder, as (N, n_cameras, 64, 64, 3) uint8."""
    from ember_tamp.observation import read_frame

    images = [read_frame(p, n_cameras)[0] for p in sorted(folder.glob("*.png"))]
    if not images:
        return np.zeros((0, n_cameras, 64, 64, 3), np.uint8)
    return np.stack(images)


def example_dir(spec: SkillSpec, stage: str) -> Path:
    return spec.examples_dir(stage)
