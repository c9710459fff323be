"""Eq. 3 against a positive-unlabelled reading of it, on the frozen latent (docs/results.md).

Run from the repository root after training::

    python docs/results/pu_experiment.py RUN WEIGHTS [PRIOR ...]

Eq. 3 calls every frame of D a negative, though D holds many frames where the stage's atom is
true (a fifth of D shows the left drawer open). Positive-unlabelled learning (nnPU, Kiryo et
al., NeurIPS 2017) reads D as unlabelled instead: a mixture with a share ``prior`` of
positives. For every registry atom this fits fresh heads for its stages on the weights' latent
(examples from skills/<skill>/examples/<stage>/ as positives, three quarters of D's episodes as
negatives or unlabelled; the learner's inputs only) and reports F1 against the simulator's truth
on the held-out episodes of D and on the ``eval grounding`` states (test objects, seed 0, 3
trials). The truth only judges; it never trains.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import torch

from ember_tamp.grounding.audit import collect, visible
from ember_tamp.learning import checkpoint
from ember_tamp.learning.losses import classifier_head_loss
from ember_tamp.learning.models import LatentHead
from ember_tamp.skillspec import SkillSpec, load_skills
from sim.examples import load_examples

sys.path.insert(0, str(Path(__file__).parent))
from probe_latent import f1, frames

STEPS = 800


def fit(z_pos: torch.Tensor, z_unl: torch.Tensor, prior: float, hidden: int, layers: int) -> LatentHead:
    head = LatentHead(z_pos.shape[1], hidden, layers, with_action=False)
    opt = torch.optim.Adam(head.parameters(), 3e-4)
    g = torch.Generator().manual_seed(0)
    for _ in range(STEPS):
        pos = z_pos[torch.randint(len(z_pos), (32,), generator=g)]
        unl = z_unl[torch.randint(len(z_unl), (128,), generator=g)]
        loss = classifier_head_loss(head, pos, unl, prior)
        opt.zero_grad()
        loss.backward()  # type: ignore[no-untyped-call]
        opt.step()
    return head


def rates(fires: torch.Tensor, holds: torch.Tensor) -> str:
    """Recall on the frames where the stage holds and false-positive rate on the rest, with F1."""
    recall = float(fires[holds].float().mean()) if holds.any() else float("nan")
    fpr = float(fires[~holds].float().mean()) if (~holds).any() else float("nan")
    return f"{recall:.2f}/{fpr:.2f} ({f1(fires, holds)['f1']:.2f})"


def final_stage_truth(spec: SkillSpec, atoms: frozenset[str]) -> bool | None:
    """Whether a skill's final stage holds, from the true atoms; None where the cameras cannot see it."""
    words = spec.action.split("-")
    if words[0] == "close":
        return f"(opened {'-'.join(words[1:])})" not in atoms
    if words[0] == "open":
        return f"(opened {'-'.join(words[1:])})" in atoms
    if words[0] == "grasp":
        return any(a.startswith("(in ") and a.endswith(" robot)") for a in atoms)
    if words[0] == "insert":
        if not visible("(inserted ?)", atoms):
            return None
        return any(a.startswith("(inserted ") for a in atoms)
    place = {"place-on-desk": "desk", "place-in-cabinet": "cabinet"}.get(spec.action) or spec.action.split("-in-")[-1]
    if not visible(f"(at ? {place})", atoms):
        return None
    return "(grasped robot)" not in atoms and any(a.startswith("(at ") and a.endswith(f" {place})") for a in atoms)


def main(run: Path, weights: Path, guesses: dict[str, float]) -> None:
    torch.manual_seed(0)
    model, _ = checkpoint.load(weights)
    cfg = model.cfg
    skills = load_skills()
    obs, truth, episode = frames(run)
    with torch.no_grad():
        z = torch.cat([model.encode(obs[i : i + 256]) for i in range(0, len(obs), 256)])
    held_out = torch.from_numpy(episode % 4 == 3)
    z_unl = z[~held_out]

    class _Cams:
        cameras = cfg.cameras

    audit_states = collect(_Cams(), "test", 0, 3)  # type: ignore[arg-type]
    with torch.no_grad():
        z_audit = model.encode(np.stack([s[0] for s in audit_states]))
    audit_truth = [s[1] for s in audit_states]
    print("Each final-stage classifier: recall / false-positive rate (F1), held-out D · eval-grounding states")
    print("| stage | share of D where it holds | Eq. 3 | nnPU, prior = that share | nnPU, prior = guess |")
    print("|---|---|---|---|---|")
    for spec in skills.values():
        stage = spec.stages[-1].name
        labels = [final_stage_truth(spec, t) for t in truth]
        judged = torch.tensor([x is not None for x in labels])
        holds = torch.tensor([bool(x) for x in labels])
        share = float(holds[judged & ~held_out].float().mean())
        pos = load_examples(spec.examples_dir(stage), len(cfg.cameras))
        with torch.no_grad():
            z_pos = model.encode(pos)
        a_labels = [final_stage_truth(spec, t) for t in audit_truth]
        a_judged = torch.tensor([x is not None for x in a_labels])
        a_holds = torch.tensor([bool(x) for x in a_labels])
        cells = []
        for prior in (0.0, share, guesses.get(spec.name)):
            if prior is None:
                cells.append("—")
                continue
            head = fit(z_pos, z_unl, prior, cfg.hidden, cfg.head_layers)
            with torch.no_grad():
                d = rates(head(z)[judged & held_out] > 0, holds[judged & held_out])
                a = rates(head(z_audit)[a_judged] > 0, a_holds[a_judged])
            cells.append(f"{d} · {a}")
        print(f"| {spec.name}/{stage} | {share:.3f} | " + " | ".join(cells) + " |", flush=True)


if __name__ == "__main__":
    main(Path(sys.argv[1]), Path(sys.argv[2]), {k: float(v) for k, v in (a.split("=") for a in sys.argv[3:])})
