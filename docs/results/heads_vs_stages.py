"""Which source reads each atom better on validation objects (docs/results.md, "A tenth session").

Run from the repository root::

    python docs/results/heads_vs_stages.py RUN [WEIGHTS [HEADS]]
    python docs/results/heads_vs_stages.py d:RUN [WEIGHTS [HEADS]]

On the validation frames that ``ember-tamp train-grounding --run RUN`` recorded (validation
objects, the heads' calibration set), each atom's F1 when read by the grounding heads (HEADS,
default ``weights/grounding.safetensors``, with their calibration) and by the skills' stage
classifiers (WEIGHTS, default ``weights/ember.safetensors``, with the calibration beside them),
judged where the cameras can see the atom. The rule fixed before the test objects were looked
at: an atom is bound ``head: true`` when the heads' F1 here is at least the stages'.

With ``d:RUN`` the frames are instead eight of every episode of the EMBER run RUN's dataset D
(the robot's own trajectories, train objects; the simulator's truth recorded beside D, read
for evaluation only), as ``probe_latent.py`` picks them: the states the executive meets.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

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


def main(argv: list[str]) -> dict[str, dict[str, float]]:
    run = Path(argv[0])
    weights = Path(argv[1]) if len(argv) > 1 else paths.ROOT / "weights" / "ember.safetensors"
    heads = Path(argv[2]) if len(argv) > 2 else hd.DEFAULT
    sha = load_domain(paths.DOMAIN).sha256
    bindings = load_registry()
    by_heads = Grounder.from_checkpoint(weights, sha, bindings, heads=heads)
    by_stages = Grounder.from_checkpoint(weights, sha, bindings, heads=None)
    if str(run).startswith("d:"):
        sys.path.insert(0, str(Path(__file__).parent))
        from probe_latent import frames

        obs, labels, _ = frames(Path(str(run)[2:]))
    else:
        obs, labels = hd.load_frames(run, "val")
    y, m = hd.targets(labels, bindings)
    table: dict[str, dict[str, float]] = {}
    p: dict[str, list[np.ndarray]] = {"heads": [], "stages": []}
    for i in range(0, len(obs), 128):
        for name, g in (("heads", by_heads), ("stages", by_stages)):
            p[name].append(np.array([[r.p for r in row] for row in g.read(obs[i : i + 128])]))
    for j, b in enumerate(bindings):
        judged = m[:, j].numpy() > 0
        truth = y[:, j].numpy()[judged] > 0
        table[b.atom] = {
            "positives": int(truth.sum()),
            "judged": int(judged.sum()),
            **{name: f1(np.concatenate(p[name])[judged, j] > 0.5, truth) for name in p},
        }
    return table


if __name__ == "__main__":
    result = main(sys.argv[1:])
    print("| atom | positives / judged | stages (calibrated) | heads |")
    print("|---|---|---|---|")
    for atom, r in result.items():
        print(f"| `{atom}` | {r['positives']}/{r['judged']} | {r['stages']:.2f} | {r['heads']:.2f} |")
    print(json.dumps(result))
