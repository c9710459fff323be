"""Eq. 3 against a positive-unlabelled reading of it, on the frozen latent (docs/results.md).

Run from the repository root after training::

    python docs/results/pu_experiment.py RUN WEIGHTS [SKILL=PRIOR ...]

Eq. 3 calls every frame of D a negative, though D holds many frames where the stage holds (a
fifth of D shows the left drawer open). Positive-unlabelled learning (nnPU, Kiryo et al.,
NeurIPS 2017) reads D as unlabelled instead: a mixture with a share ``prior`` of positives.
For every skill's final stage this fits fresh heads on the weights' latent (examples from
skills/<skill>/examples/<stage>/ as positives, three quarters of D's episodes as negatives or
unlabelled; the learner's inputs only): by Eq. 3, by nnPU at the share of D where the stage
truly holds, and by nnPU at the prior given as ``SKILL=PRIOR``. It prints recall /
false-positive rate (F1) against the simulator's truth on the held-out episodes of D and on
the ``eval grounding`` states (test objects, seed 0, 3 trials). The truth only judges; it
never trains.

The helpers here are shared with ``matched_examples.py``.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch

from ember_tamp.grounding.audit import collect, visible
from ember_tamp.learning import checkpoint
from ember_tamp.learning.losses import classifier_head_loss
from ember_tamp.learning.models import EmberModel, LatentHead
from ember_tamp.skillspec import SkillSpec, load_skills
from sim.examples import load_examples
from sim.stages import atom_matches

sys.path.insert(0, str(Path(__file__).parent))
from probe_latent import encode, f1, frames

STEPS = 800


@dataclass(frozen=True)
class Frames:
    """The latents and true atoms of D's sampled frames and of the ``eval grounding`` states."""

    z: torch.Tensor
    truth: list[frozenset[str]]
    held_out: torch.Tensor  # a quarter of D's episodes, by index
    episode: np.ndarray  # the episode index of each frame
    z_audit: torch.Tensor
    audit_truth: list[frozenset[str]]


def prepare(run: Path, weights: Path) -> tuple[EmberModel, Frames]:
    model, _ = checkpoint.load(weights)
    obs, truth, episode = frames(run)
    states = collect(model.cfg.cameras, "test", 0, 3)
    z_audit = encode(model, np.stack([s[0] for s in states]))
    held_out = torch.from_numpy(episode % 4 == 3)
    return model, Frames(encode(model, obs), truth, held_out, episode, z_audit, [s[1] for s in states])


def final_stage_truth(spec: SkillSpec, atoms: frozenset[str]) -> bool | None:
    """Whether a skill's final stage holds, judged from the true atoms by its ``when`` lines.

    None where the cameras cannot see it (``audit.visible``). Conditions on the arm's pose
    (``lifted``, say) are not in the atoms and are not judged.
    """
    holds = True
    for line in spec.stages[-1].when:
        head, _, arg = line.partition(" ")
        if head in ("holds", "not"):
            if not visible(arg, atoms):
                return None
            holds &= atom_matches(arg, atoms) == (head == "holds")
        elif head == "shut":
            holds &= f"(opened {arg})" not in atoms
    return holds


def labels(spec: SkillSpec, truth: list[frozenset[str]]) -> tuple[torch.Tensor, torch.Tensor]:
    """(judged, holds) masks of a skill's final stage over frames with these true atoms."""
    found = [final_stage_truth(spec, t) for t in truth]
    return torch.tensor([x is not None for x in found]), torch.tensor([bool(x) for x in found])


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


def judge(head: LatentHead, spec: SkillSpec, fr: Frames) -> str:
    """The head's rates on D's held-out episodes, then on the ``eval grounding`` states."""
    judged, holds = labels(spec, fr.truth)
    a_judged, a_holds = labels(spec, fr.audit_truth)
    test = judged & fr.held_out
    with torch.no_grad():
        on_d = rates(head(fr.z)[test] > 0, holds[test])
        on_audit = rates(head(fr.z_audit)[a_judged] > 0, a_holds[a_judged])
    return f"{on_d} · {on_audit}"


def main(run: Path, weights: Path, guesses: dict[str, float]) -> None:
    torch.manual_seed(0)
    model, fr = prepare(run, weights)
    cfg = model.cfg
    z_unl = fr.z[~fr.held_out]
    print("Each final-stage classifier: recall / false-positive rate (F1), held-out D · eval-grounding states")
    print("| stage | share of D where it holds | Eq. 3 | nnPU, prior = that share | nnPU, prior = guess |")
    print("|---|---|---|---|---|")
    for spec in load_skills().values():
        stage = spec.stages[-1].name
        judged, holds = labels(spec, fr.truth)
        share = float(holds[judged & ~fr.held_out].float().mean())
        z_pos = encode(model, load_examples(spec.examples_dir(stage), len(cfg.cameras)))
        cells = []
        for prior in (0.0, share, guesses.get(spec.name)):
            if prior is None:
                cells.append("—")
                continue
            cells.append(judge(fit(z_pos, z_unl, prior, cfg.hidden, cfg.head_layers), spec, fr))
        print(f"| {spec.name}/{stage} | {share:.3f} | " + " | ".join(cells) + " |", flush=True)


if __name__ == "__main__":
    main(Path(sys.argv[1]), Path(sys.argv[2]), {k: float(v) for k, v in (a.split("=") for a in sys.argv[3:])})
