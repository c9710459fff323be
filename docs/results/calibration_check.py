"""Grounding F1 per atom for weights files: raw, Platt-calibrated on validation states, and a ceiling.

    python docs/results/calibration_check.py WEIGHTS [WEIGHTS ...]

The states are `eval grounding`'s (test objects, seed 0, 3 episodes per row and task) and
`calibrate`'s (validation objects, seed 1, 6 episodes), collected once for all the files. For
each atom: F1 on validation states (raw; calibrated in-sample), on test states (raw; calibrated
on the validation fit, as `calibrate` then `eval grounding` do), and the best F1 any threshold
on the raw logit would give on the test states (chosen on them: a ceiling, not a result).
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from ember_tamp.grounding.audit import collect, visible
from ember_tamp.grounding.calibration import fit_platt
from ember_tamp.grounding.grounder import Grounder
from ember_tamp.grounding.registry import load_registry
from ember_tamp.learning import checkpoint
from ember_tamp.planning.domain import load_domain


def f1(pred: np.ndarray, truth: np.ndarray) -> float:
    tp, fp, fn = (pred & truth).sum(), (pred & ~truth).sum(), (~pred & truth).sum()
    return float(2 * tp / (2 * tp + fp + fn)) if tp + fp + fn else 1.0


def _logits(g: Grounder, obs: np.ndarray) -> np.ndarray:
    return np.concatenate([g.atom_logits(obs[i : i + 64]) for i in range(0, len(obs), 64)])


def main(files: list[str]) -> None:
    sha = load_domain(Path("domain/ember.pddl")).sha256
    bindings = load_registry()
    grounders = [Grounder(checkpoint.load(Path(f), sha)[0], bindings) for f in files]
    splits = {"val": collect(grounders[0].cameras, "val", 1, 6), "test": collect(grounders[0].cameras, "test", 0, 3)}
    obs = {k: np.stack([s[0] for s in v]) for k, v in splits.items()}
    labels = {k: np.array([[any(b.matches(a) for a in s[1]) for b in bindings] for s in v]) for k, v in splits.items()}
    seen = {k: np.array([[visible(b.atom, s[1]) for b in bindings] for s in v]) for k, v in splits.items()}
    for name, g in zip(files, grounders, strict=True):
        logit = {k: _logits(g, o) for k, o in obs.items()}
        print(f"{name}\n  {'atom':24s} val raw / calibrated   test raw / calibrated / ceiling")
        for j, b in enumerate(bindings):
            mv, mt = seen["val"][:, j], seen["test"][:, j]
            lv, yv, lt, yt = logit["val"][mv, j], labels["val"][mv, j], logit["test"][mt, j], labels["test"][mt, j]
            platt = fit_platt(lv, yv)
            ceiling = max(f1(lt > t, yt) for t in np.concatenate([[-np.inf], lt]))
            print(
                f"  {b.atom:24s} {f1(lv > 0, yv):.3f} / {f1(platt.apply(lv) > 0, yv):.3f}"
                f"          {f1(lt > 0, yt):.3f} / {f1(platt.apply(lt) > 0, yt):.3f} / {ceiling:.3f}"
            )


if __name__ == "__main__":
    main(sys.argv[1:])
