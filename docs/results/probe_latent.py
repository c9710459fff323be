"""How much of each grounded atom the frozen latent keeps: a supervised probe (docs/results.md).

Run from the repository root after training::

    python docs/results/probe_latent.py RUN [WEIGHTS ...]

Eight frames of every episode of the run's D are labelled with the simulator's true atoms (the
registry's bindings, judged only where the cameras can see them, as in ``eval grounding``).
For each weights file (default: the run's own checkpoint), the frames are encoded with its
encoder and one fresh head per atom (the shipped classifier architecture, balanced BCE, 800
steps) is trained on the *true labels* of three quarters of the episodes and tested on the
rest. The labels are privileged, so this is a diagnosis, never training: its F1 is a ceiling
for any classifier on that latent, whatever its examples and negatives. ``--pixels`` adds the
same probe on the pixels (the ``ember-no-vae`` head architecture) as the ceiling of the images.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import torch
from torch.nn import functional as F

from ember_tamp.grounding.audit import visible
from ember_tamp.grounding.registry import load_registry
from ember_tamp.learning import checkpoint
from ember_tamp.learning.dataset import EpisodeStore
from ember_tamp.learning.models import LatentHead, PixelHead, to_input

FRAMES_PER_EPISODE = 8
STEPS = 800


def frames(run: Path) -> tuple[np.ndarray, list[frozenset[str]], np.ndarray]:
    """Pixels, true atoms and episode index of eight frames of every episode of D."""
    store = EpisodeStore(run / "data")
    rng = np.random.default_rng(0)
    obs, truth, episode = [], [], []
    for e in store.entries:
        record = store.record(e.index)["truth"]
        picks = np.sort(rng.choice(e.length + 1, size=FRAMES_PER_EPISODE, replace=False))
        obs.append(np.array(store.obs(e.index))[picks])
        truth += [frozenset(record[i]) for i in picks]
        episode += [e.index] * len(picks)
    return np.concatenate(obs), truth, np.array(episode)


def f1(fires: torch.Tensor, holds: torch.Tensor) -> dict[str, float]:
    tp = float((fires & holds).sum())
    precision = tp / max(float(fires.sum()), 1.0)
    recall = tp / max(float(holds.sum()), 1.0)
    return {
        "precision": round(precision, 3),
        "recall": round(recall, 3),
        "f1": round(2 * precision * recall / (precision + recall), 3) if precision + recall else 0.0,
    }


def probe(x: torch.Tensor, make_head: object, holds: torch.Tensor, train: torch.Tensor, test: torch.Tensor) -> dict:
    head = make_head()  # type: ignore[operator]
    opt = torch.optim.Adam(head.parameters(), 3e-4)
    pos, neg = train[holds[train]], train[~holds[train]]
    g = torch.Generator().manual_seed(0)
    for _ in range(STEPS):
        p = pos[torch.randint(len(pos), (32,), generator=g)]
        n = neg[torch.randint(len(neg), (32,), generator=g)]
        loss = 0.5 * (
            F.binary_cross_entropy_with_logits(head(x[p]), torch.ones(len(p)))
            + F.binary_cross_entropy_with_logits(head(x[n]), torch.zeros(len(n)))
        )
        opt.zero_grad()
        loss.backward()  # type: ignore[no-untyped-call]
        opt.step()
    with torch.no_grad():
        fires = torch.cat([torch.sigmoid(head(x[test[i : i + 256]])) > 0.5 for i in range(0, len(test), 256)])
    return f1(fires, holds[test])


def main(run: Path, weights: list[Path], pixels: bool) -> None:
    torch.manual_seed(0)
    obs, truth, episode = frames(run)
    bindings = load_registry()
    held_out = torch.from_numpy(episode % 4 == 3)
    print(f"{len(obs)} frames of {len(set(episode.tolist()))} episodes; a quarter of the episodes held out")
    inputs: dict[str, tuple[torch.Tensor, object]] = {}
    for w in weights:
        model, _ = checkpoint.load(w)
        with torch.no_grad():
            z = torch.cat([model.encode(obs[i : i + 256]) for i in range(0, len(obs), 256)])
        cfg = model.cfg
        inputs[str(w)] = (z, lambda cfg=cfg, d=z.shape[1]: LatentHead(d, cfg.hidden, cfg.head_layers, False))
    if pixels:
        cfg = model.cfg
        x = to_input(obs)
        inputs["pixels"] = (
            x,
            lambda cfg=cfg, c=x.shape[1]: PixelHead(c, (16, 32, 64, 64), cfg.image_size, 128, False),
        )
    header = "| atom | positives / judged | " + " | ".join(f"F1 ({name})" for name in inputs) + " |"
    print(header)
    print("|---" * (2 + len(inputs)) + "|")
    for b in bindings:
        judged = torch.tensor([visible(b.atom, t) for t in truth])
        holds = torch.tensor([any(b.matches(a) for a in t) for t in truth])
        train = torch.nonzero(judged & ~held_out).squeeze(1)
        test = torch.nonzero(judged & held_out).squeeze(1)
        if holds[train].sum() < 2 or (~holds[train]).sum() < 2:
            print(f"| `{b.atom}` | {int(holds[judged].sum())}/{int(judged.sum())} | too few to probe |")
            continue
        cells = []
        for x, make in inputs.values():
            r = probe(x, make, holds, train, test)
            cells.append(f"{r['f1']:.2f} (P {r['precision']:.2f}, R {r['recall']:.2f})")
        print(f"| `{b.atom}` | {int(holds[judged].sum())}/{int(judged.sum())} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    run = Path(args[0] if args else "runs/ember")
    main(run, [Path(a) for a in args[1:]] or [run / "model.safetensors"], "--pixels" in sys.argv)
