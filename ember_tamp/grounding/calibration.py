"""Per-atom calibration of the classifiers: Platt scaling fitted on labelled validation states.

A stage classifier is trained to separate a person's success examples from the robot's own
frames; its logit is a score, not a probability of the atom on the states the executive meets.
Platt scaling (Platt, 1999) maps each atom's logit ``l`` to ``sigmoid(scale * l + bias)``,
the two numbers fitted by maximum likelihood on held-out states whose truth is known: here the
simulator's, on the *validation* objects (the audit's figures are then read on the test objects,
which neither the classifiers nor the calibration have seen). On a real robot the labels are a
person's, a few hundred frames. Platt's smoothed targets keep a separable atom's scale finite.

The file sits beside the weights (``<weights>.calibration.json``), names the weights it was
fitted for by their SHA-256, and is refused for any other. An older file of the form
``{atom: temperature}`` reads as ``scale = 1 / temperature``, ``bias = 0``.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ember_tamp.errors import BadInput, Problem, closest

FORMAT = "ember-tamp calibration 1"
FIELDS = {"scale", "bias", "positives", "judged", "inverted"}


def calibration_path(weights: Path) -> Path:
    """Where the calibration of ``weights`` lives: beside them, ``<weights>.calibration.json``."""
    return weights.with_suffix(".calibration.json")


@dataclass(frozen=True)
class Platt:
    """``p = sigmoid(scale * logit + bias)`` for one atom, and the states it was fitted on."""

    scale: float = 1.0
    bias: float = 0.0
    positives: int = 0
    judged: int = 0
    inverted: bool = False

    def apply(self, logit: float) -> float:
        """The calibrated logit."""
        return self.scale * logit + self.bias


def fit_platt(logits: np.ndarray, labels: np.ndarray, ridge: float = 1e-3, iters: int = 100) -> Platt:
    """Platt scaling: the (scale, bias) of largest likelihood, by Newton's method with a line search.

    The targets are Platt's smoothed ones, ``(n+ + 1) / (n+ + 2)`` for a positive and
    ``1 / (n- + 2)`` for a negative, which keeps a separable atom's scale finite; a small ridge
    (on the standardised logit) keeps the fit well posed. Calibration may only rescale a
    classifier, never reverse it: when the best slope is not positive (the classifier ranks the
    atom's states below the others), the identity is kept and ``inverted`` says so. An atom
    with one class only keeps the identity too.
    """
    x = np.asarray(logits, dtype=np.float64).ravel()
    y = np.asarray(labels, dtype=bool).ravel()
    pos, neg = int(y.sum()), int((~y).sum())
    if pos == 0 or neg == 0:
        return Platt(positives=pos, judged=pos + neg)
    t = np.where(y, (pos + 1) / (pos + 2), 1 / (neg + 2))
    mean, std = float(x.mean()), float(x.std()) or 1.0
    features = np.stack([(x - mean) / std, np.ones_like(x)], axis=1)
    penalty = ridge * len(x) * np.diag([1.0, 0.0])

    def loss(w: np.ndarray) -> float:
        z = features @ w
        return float(np.sum(np.logaddexp(0.0, z) - t * z) + 0.5 * w @ penalty @ w)

    w = np.array([1.0, 0.0])
    for _ in range(iters):
        p = 1 / (1 + np.exp(-np.clip(features @ w, -500, 500)))
        grad = features.T @ (p - t) + penalty @ w
        hess = (features * (p * (1 - p))[:, None]).T @ features + penalty + 1e-12 * np.eye(2)
        step, size, before = np.linalg.solve(hess, grad), 1.0, loss(w)
        while loss(w - size * step) > before and size > 1e-8:
            size /= 2
        w = w - size * step
        if float(np.abs(size * step).max()) < 1e-10:
            break
    scale, bias = float(w[0] / std), float(w[1] - w[0] * mean / std)
    if scale <= 0:
        return Platt(positives=pos, judged=pos + neg, inverted=True)
    return Platt(scale, bias, pos, pos + neg)


def fit(atom_logits: Mapping[str, Sequence[float]], atom_labels: Mapping[str, Sequence[bool]]) -> dict[str, Platt]:
    """One Platt map per atom from the atoms' logits and truths on the states where they are judged."""
    return {a: fit_platt(np.asarray(atom_logits[a]), np.asarray(atom_labels[a])) for a in atom_logits}


def to_json(maps: Mapping[str, Platt]) -> dict[str, dict[str, Any]]:
    """Each atom's map as the file and ``--json`` write it."""
    return {a: {k: _round(v) for k, v in asdict(m).items()} for a, m in maps.items()}


def document(maps: dict[str, Platt], weights_sha256: str, **provenance: Any) -> str:
    """The calibration file's text."""
    doc = {"format": FORMAT, "weights_sha256": weights_sha256, **provenance, "atoms": to_json(maps)}
    return json.dumps(doc, indent=2) + "\n"


def load(path: Path, weights_sha256: str, atoms: Sequence[str]) -> dict[str, Platt]:
    """Read a calibration file; refuse one for other weights, unknown atoms or a malformed file."""
    try:
        doc = json.loads(path.read_text())
    except json.JSONDecodeError as e:
        raise BadInput(Problem(f"not JSON: {e.msg}", path, e.lineno)) from None
    if not isinstance(doc, dict):
        raise BadInput(Problem("expected a JSON object (atom → map)", path))
    if "format" not in doc:  # the older {atom: temperature} form
        entries: dict[str, Any] = {a: {"scale": 1 / t} for a, t in doc.items() if _positive(t)}
        bad = [a for a, t in doc.items() if not _positive(t)]
        if bad:
            raise BadInput(Problem(f"temperature of {bad[0]} must be a positive number", path))
    else:
        if doc["format"] != FORMAT:
            raise BadInput(Problem(f"unknown format {doc['format']!r}, expected {FORMAT!r}", path))
        if doc.get("weights_sha256") != weights_sha256:
            raise BadInput(
                Problem(
                    f"fitted for other weights (sha256 {str(doc.get('weights_sha256'))[:12]}…, these are "
                    f"{weights_sha256[:12]}…); fit it again with `ember-tamp calibrate`",
                    path,
                )
            )
        entries = doc.get("atoms", {})
        if not isinstance(entries, dict):
            raise BadInput(Problem("expected 'atoms' to map each atom to its scale and bias", path))
    maps = {}
    for atom, entry in entries.items():
        if atom not in atoms:
            raise BadInput(Problem(f"no binding for atom {atom}", path, hint=closest(atom, atoms)))
        if not isinstance(entry, dict) or set(entry) - FIELDS:
            got = sorted(entry) if isinstance(entry, dict) else type(entry).__name__
            raise BadInput(Problem(f"{atom}: expected keys among {sorted(FIELDS)}; got {got}", path))
        numbers = [entry.get(k, 0.0) for k in ("scale", "bias")]
        if not all(isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v) for v in numbers):
            raise BadInput(Problem(f"{atom}: scale and bias must be finite numbers", path))
        maps[atom] = Platt(**entry)
    return maps


def _round(v: object) -> object:
    return round(v, 6) if isinstance(v, float) else v


def _positive(t: object) -> bool:
    return isinstance(t, int | float) and not isinstance(t, bool) and t > 0
