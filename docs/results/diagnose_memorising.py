"""Why Eq. 3's classifiers fired on nothing but their examples, and what noise on the latents does.

Run from the repository root on a training run directory (docs/learning.md, docs/results.md)::

    python docs/results/diagnose_memorising.py runs/ember-attempt1

Eight frames of every episode of D are encoded with the run's frozen encoder. Fresh heads for
``close-left-drawer/closed`` (the shipped five-layer architecture, 800 steps, balanced Eq. 3,
half the negatives from the skill's own trajectories as ``skill_negatives: 0.5``) are fitted
with and without Gaussian noise on both sides' latents, and one linear head. The simulator's
labels only *measure* each head: how often it fires on frames of the skill's own trajectories
with the drawer truly shut (``own+``) or open (``own-``), and on other skills' frames
(``other+``, ``other-``).
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import torch
from torch.nn import functional as F

from ember_tamp.learning import checkpoint
from ember_tamp.learning.dataset import EpisodeStore
from ember_tamp.learning.models import LatentHead
from sim.examples import load_examples

SKILL, STAGE, ATOM = "close-left-drawer", "closed", "(opened left-drawer)"


def main(run: Path) -> None:
    torch.set_num_threads(1)
    model, _ = checkpoint.load(run / "model.safetensors")
    store = EpisodeStore(run / "data")
    rng = np.random.default_rng(0)
    latents, own, shut = [], [], []
    for e in store.entries:
        truth = store.record(e.index)["truth"]
        picks = rng.choice(e.length + 1, size=8, replace=False)
        latents.append(model.encode(np.array(store.obs(e.index))[picks]))
        own += [e.skill == SKILL] * 8
        shut += [ATOM not in truth[i] for i in picks]
    z, is_own, is_shut = torch.cat(latents), torch.tensor(own), torch.tensor(shut)
    examples = model.encode(load_examples(Path(f"skills/{SKILL}/examples/{STAGE}"), len(model.cfg.cameras)))
    own_idx = torch.nonzero(is_own).squeeze(1)
    n_shut = int((is_own & is_shut).sum())
    print(f"D frames: {len(z)}; of {SKILL}'s own trajectories: {len(own_idx)}, drawer shut in {n_shut}")

    def fit(name: str, noise: float = 0.0, linear: bool = False) -> None:
        torch.manual_seed(0)
        head: torch.nn.Module = (
            torch.nn.Linear(z.shape[1], 1)
            if linear
            else LatentHead(z.shape[1], model.cfg.hidden, model.cfg.head_layers, False)
        )
        opt = torch.optim.Adam(head.parameters(), 3e-3 if linear else 3e-4)

        def logit(x: torch.Tensor) -> torch.Tensor:
            out: torch.Tensor = head(x)
            return out.reshape(-1)

        for _ in range(800):
            pos = examples[torch.randint(len(examples), (32,))]
            neg = z[torch.cat([own_idx[torch.randint(len(own_idx), (96,))], torch.randint(len(z), (96,))])]
            pos, neg = pos + noise * torch.randn_like(pos), neg + noise * torch.randn_like(neg)
            loss = 0.5 * (
                F.binary_cross_entropy_with_logits(logit(pos), torch.ones(len(pos)))
                + F.binary_cross_entropy_with_logits(logit(neg), torch.zeros(len(neg)))
            )
            opt.zero_grad()
            loss.backward()  # type: ignore[no-untyped-call]
            opt.step()
        with torch.no_grad():
            fires, on_examples = (
                torch.sigmoid(logit(z)) > 0.5,
                float((torch.sigmoid(logit(examples)) > 0.5).float().mean()),
            )
        cells: dict[str, float | None] = {"examples": round(on_examples, 3)}
        for o, o_name in ((True, "own"), (False, "other")):
            for s, s_name in ((True, "+"), (False, "-")):
                m = (is_own == o) & (is_shut == s)
                cells[o_name + s_name] = round(float(fires[m].float().mean()), 3) if m.any() else None
        print(f"{name:>22}: {cells}")

    fit("no noise")
    fit("linear head", linear=True)
    for sigma in (1.0, 1.5, 2.0):
        fit(f"noise {sigma}", noise=sigma)


if __name__ == "__main__":
    main(Path(sys.argv[1] if len(sys.argv) > 1 else "runs/ember"))
