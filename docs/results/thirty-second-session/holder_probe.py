"""Would the oracle's organize-markers runs get further with room in the cup? A probe, not shipped.

Run from the repository root::

    python docs/results/thirty-second-session/holder_probe.py ARM SEED ...

ARM is ``centre`` (the shipped oracle and cup), ``free`` (the oracle's insertion aims the marker at
the point of the cup farthest from the markers already inserted there, instead of the cup's centre),
``wide`` (the shipped aim, the cup 5.2 cm inside instead of 3.4: ``holder.inner_half`` 0.026,
``outer_half`` 0.035) or ``wide-free`` (both). Each seed runs ``ember-tamp run --goal
goals/organize-markers.pddl --executor oracle --objects test`` (the truth's grounding) with the
change patched in for this process only; prints one JSON line per run. Nothing here is shipped:
the scene and the oracle stay as they are until a protocol measures the change.
"""

from __future__ import annotations

import json
import sys
from collections.abc import Iterator

import numpy as np

import sim.oracle as oracle
import sim.scene as scene_module
from sim import truth
from sim.config import load_config

shipped_insert = oracle.insert_marker


def free_aim(scene: scene_module.DeskScene, targets: tuple[str, ...] = ()) -> Iterator[np.ndarray]:
    """The shipped insertion, the holder's pose moved for it to the cup's freest point."""
    hpos, horn = scene.pose(scene.holder)
    others = [n for n, it in scene.items.items() if it.kind == "marker" and truth.inserted(scene, n)]
    if not others:  # an empty cup: the shipped aim, at its centre
        yield from shipped_insert(scene, targets)
        return
    h, r = scene.cfg.holder, scene.cfg.marker.radius
    reach = h.inner_half - r - 0.001
    grid = np.linspace(-reach, reach, 9)
    points = np.array([(x, y) for x in grid for y in grid]) + hpos[:2]
    ends = [oracle._shape(scene, n) for n in others]  # a marker's two end rings
    axes = [np.linspace(e[:8].mean(0), e[8:].mean(0), 11)[:, :2] for e in ends]
    clear = [min(np.linalg.norm(a - q, axis=1).min() for a in axes) for q in points]
    best = points[int(np.argmax(clear))]
    real = scene.pose

    def pose(body: int) -> tuple[np.ndarray, np.ndarray]:
        if body == scene.holder:
            return np.array([best[0], best[1], hpos[2]]), horn
        return real(body)

    steps = shipped_insert(scene, targets)
    scene.pose = pose  # the shipped controller reads the holder's position once, before its first step
    try:
        first = next(steps, None)
    finally:
        del scene.pose  # the truth and everything else read the real holder
    if first is not None:
        yield first
        yield from steps


def main(arm: str, seeds: list[int]) -> None:
    if arm not in ("centre", "free", "wide", "wide-free"):
        raise SystemExit(f"unknown arm {arm!r}; arms are centre, free, wide, wide-free")
    if arm.startswith("wide"):
        wide = load_config().replace("holder", inner_half=0.026, outer_half=0.035)
        scene_module.load_config = lambda *a, **k: wide  # DeskScene() reads it at construction
    if arm.endswith("free"):
        oracle.insert_marker = free_aim  # the oracle's table looks the name up at each call
    from typer.testing import CliRunner

    from ember_tamp.cli import app

    for seed in seeds:
        args = ["run", "--goal", "goals/organize-markers.pddl", "--executor", "oracle", "--objects", "test"]
        result = CliRunner().invoke(app, [*args, "--seed", str(seed), "--json"])
        r = json.loads(result.stdout.strip().splitlines()[-1])
        keep = {k: r[k] for k in ("success", "skills_executed", "steps", "budget")}
        print(json.dumps({"arm": arm, "seed": seed, **keep}), flush=True)


if __name__ == "__main__":
    main(sys.argv[1], [int(s) for s in sys.argv[2:]])
