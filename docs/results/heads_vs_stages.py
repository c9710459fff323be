"""Which source reads each atom better on validation objects (docs/results.md, "A tenth session").

Run from the repository root::

    python docs/results/heads_vs_stages.py RUN [WEIGHTS [HEADS ...]]
    python docs/results/heads_vs_stages.py d:RUN [WEIGHTS [HEADS ...]]
    python docs/results/heads_vs_stages.py own:SEED:TRIALS [WEIGHTS [HEADS ...]]

On the validation frames that ``ember-tamp train-grounding --run RUN`` recorded (validation
objects, the heads' calibration set), each atom's F1 when read by the grounding heads (HEADS,
default ``weights/grounding.safetensors``, with their calibration) and by the skills' stage
classifiers (WEIGHTS, default ``weights/ember.safetensors``, with the calibration beside them),
judged where the cameras can see the atom. The rule fixed before the test objects were looked
at: an atom is bound ``head: true`` when the heads' F1 here is at least the stages'.

With ``d:RUN`` the frames are instead eight of every episode of the EMBER run RUN's dataset D
(the robot's own trajectories, train objects; the simulator's truth recorded beside D, read
for evaluation only), as ``probe_latent.py`` picks them: the states the executive meets.

With ``own:SEED:TRIALS`` the frames are the shipped learned skills' own rollouts on the
**test** objects: each skill row's EMBER skill (WEIGHTS, Table 1's protocol: up to 100 steps,
stopping when its classifier believes it succeeded) from TRIALS seeded starts, a frame every
10 steps and the last, with the simulator's truth read beside them for the judging only.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any

import numpy as np

from ember_tamp import paths
from ember_tamp.grounding import audit
from ember_tamp.grounding import heads as hd
from ember_tamp.grounding.grounder import Grounder
from ember_tamp.grounding.registry import load_registry
from ember_tamp.planning.domain import load_domain


def f1(fires: np.ndarray, truth: np.ndarray) -> float:
    score = audit.f1(fires, truth)
    return float("nan") if score is None else round(score, 3)


def own_frames(weights: Path, seed: int, trials: int) -> tuple[np.ndarray, list[frozenset[str]]]:
    """Frames of the learned skills' own rollouts on test objects, and their true atoms."""
    from ember_tamp.evaluation import run_learned
    from ember_tamp.learning import checkpoint
    from ember_tamp.skillspec import load_skills
    from sim import samplers, truth
    from sim.scene import DeskScene

    model, _ = checkpoint.load(weights, load_domain(paths.DOMAIN).sha256)
    skills = load_skills()
    obs: list[np.ndarray] = []
    labels: list[frozenset[str]] = []
    with DeskScene(cameras=tuple(model.cfg.cameras)) as scene:

        def record(t: int, _policy: object = None) -> None:
            if t % 10 == 0:
                obs.append(scene.render())
                labels.append(truth.ground_truth(scene))

        for r, row in enumerate(samplers.SKILL_ROWS):
            for i in range(trials):
                start = samplers.sample_skill(scene, row, np.random.default_rng([seed, r, i]), "test")
                assert start.action is not None
                run_learned(scene, model, skills[start.action], "ember", 100, [seed, r, i], None, on_step=record)
                obs.append(scene.render())
                labels.append(truth.ground_truth(scene))
    return np.stack(obs), labels


def main(argv: list[str]) -> dict[str, dict[str, Any]]:
    run = Path(argv[0])
    weights = Path(argv[1]) if len(argv) > 1 else paths.ROOT / "weights" / "ember.safetensors"
    heads = [Path(a) for a in argv[2:]] or [hd.DEFAULT]
    sha = load_domain(paths.DOMAIN).sha256
    bindings = load_registry()
    sources = {"stages": Grounder.from_checkpoint(weights, sha, bindings, heads=None)}
    for h in heads:  # a column per heads file: "heads" for one, else each file's name
        sources["heads" if len(heads) == 1 else h.stem] = Grounder.from_checkpoint(weights, sha, bindings, heads=h)
    if str(run).startswith("d:"):
        sys.path.insert(0, str(Path(__file__).parent))
        from probe_latent import frames

        obs, labels, _ = frames(Path(str(run)[2:]))
    elif str(run).startswith("own:"):
        _, seed, trials = str(run).split(":")
        obs, labels = own_frames(weights, int(seed), int(trials))
    else:
        stored = json.loads((run / "heads-config.json").read_text())
        obs, labels = hd.load_frames(run, "val", hd.HeadsConfig(**stored))
    y, m = hd.targets(labels, bindings)
    table: dict[str, dict[str, Any]] = {}
    p: dict[str, list[np.ndarray]] = {name: [] for name in sources}
    for i in range(0, len(obs), 128):
        for name, g in sources.items():
            p[name].append(np.array([[r.p for r in row] for row in g.read(obs[i : i + 128])]))
    for j, b in enumerate(bindings):
        judged = m[:, j].numpy() > 0
        truth = y[:, j].numpy()[judged] > 0
        fires = {name: np.concatenate(p[name])[judged, j] > 0.5 for name in p}
        table[b.atom] = {
            "positives": int(truth.sum()),
            "judged": int(judged.sum()),
            **{name: f1(fires[name], truth) for name in p},
            "false alarms, misses": {n: [int((f & ~truth).sum()), int((~f & truth).sum())] for n, f in fires.items()},
        }
    return table


if __name__ == "__main__":
    result = main(sys.argv[1:])
    names = [k for k in next(iter(result.values())) if k not in ("positives", "judged", "false alarms, misses")]
    print("| atom | positives / judged | " + " | ".join(names) + " |")
    print("|---|---|" + "---|" * len(names))
    for atom, r in result.items():
        print(f"| `{atom}` | {r['positives']}/{r['judged']} | " + " | ".join(f"{r[n]:.2f}" for n in names) + " |")
    print(json.dumps(result))
