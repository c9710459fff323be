"""How much of each grounded atom the frozen latent keeps: a supervised probe (docs/results.md).

Run from the repository root after training::

    python docs/results/probe_latent.py RUN [WEIGHTS | pixels ...]

Eight frames of every episode of the run's D are labelled with the simulator's true atoms (the
registry's bindings, judged only where the cameras can see them, as in ``eval grounding``).
For each weights file (default: the run's own checkpoint), the frames are encoded with its
encoder and one fresh head per atom (the shipped classifier architecture, balanced BCE, 800
steps) is trained on the *true labels* of three quarters of the episodes and tested on the
rest. The labels are privileged, so this is a diagnosis, never training: its F1 is a ceiling
for any classifier on that latent, whatever its examples and negatives. ``pixels`` in place of a
weights file fits a CNN on the pixels instead (``ember-no-vae``'s classifier, channels 16-32-64-128,
hidden 128), the same way: what the cameras show of the atom, with no latent between.
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from pathlib import Path

import numpy as np
import torch

from ember_tamp.grounding.audit import visible
from ember_tamp.grounding.registry import load_registry
from ember_tamp.learning import checkpoint
from ember_tamp.learning.config import LearnerConfig
from ember_tamp.learning.dataset import EpisodeStore
from ember_tamp.learning.losses import classifier_head_loss
from ember_tamp.learning.models import EmberModel, LatentHead, PixelHead, to_input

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


@torch.no_grad()
def encode(model: EmberModel, obs: np.ndarray, batch: int = 256) -> torch.Tensor:
    """The latents of many observations, a batch at a time."""
    return torch.cat([model.encode(obs[i : i + batch]) for i in range(0, len(obs), batch)])


def fit_and_test(
    head: torch.nn.Module,
    features: Callable[[torch.Tensor], torch.Tensor],
    holds: torch.Tensor,
    train: torch.Tensor,
    test: torch.Tensor,
) -> dict[str, float]:
    """``head`` fitted to the true labels of ``train`` by Eq. 3's balanced loss, tested on ``test``."""
    opt = torch.optim.Adam(head.parameters(), 3e-4)
    pos, neg = train[holds[train]], train[~holds[train]]
    g = torch.Generator().manual_seed(0)
    for _ in range(STEPS):
        p = pos[torch.randint(len(pos), (32,), generator=g)]
        n = neg[torch.randint(len(neg), (32,), generator=g)]
        loss = classifier_head_loss(head, features(p), features(n))
        opt.zero_grad()
        loss.backward()  # type: ignore[no-untyped-call]
        opt.step()
    with torch.no_grad():
        fires = torch.cat([head(features(test[i : i + 256])) > 0 for i in range(0, len(test), 256)])
    return f1(fires, holds[test])


def probe(
    z: torch.Tensor, cfg: LearnerConfig, holds: torch.Tensor, train: torch.Tensor, test: torch.Tensor
) -> dict[str, float]:
    """A fresh classifier head on the latent (the shipped architecture)."""
    head = LatentHead(z.shape[1], cfg.hidden, cfg.head_layers, with_action=False)
    return fit_and_test(head, lambda i: z[i], holds, train, test)


def probe_pixels(obs: np.ndarray, holds: torch.Tensor, train: torch.Tensor, test: torch.Tensor) -> dict[str, float]:
    """A fresh CNN classifier on the pixels (``ember-no-vae``'s size), fitted like ``probe``."""
    torch.manual_seed(0)
    head = PixelHead(3 * obs.shape[1], (16, 32, 64, 128), obs.shape[2], 128, with_action=False)
    return fit_and_test(head, lambda i: to_input(obs[i.numpy()]), holds, train, test)


def main(run: Path, weights: list[Path]) -> None:
    torch.manual_seed(0)
    obs, truth, episode = frames(run)
    held_out = torch.from_numpy(episode % 4 == 3)
    print(f"{len(obs)} frames of {len(set(episode.tolist()))} episodes; a quarter of the episodes held out")
    latents: dict[str, tuple[torch.Tensor, LearnerConfig] | None] = {}
    for w in weights:
        if str(w) == "pixels":
            latents["pixels"] = None
            continue
        model, _ = checkpoint.load(w)
        latents[str(w)] = (encode(model, obs), model.cfg)
    print("| atom | positives / judged | " + " | ".join(f"F1 ({name})" for name in latents) + " |")
    print("|---" * (2 + len(latents)) + "|")
    for b in load_registry():
        judged = torch.tensor([visible(b.atom, t) for t in truth])
        holds = torch.tensor([any(b.matches(a) for a in t) for t in truth])
        train = torch.nonzero(judged & ~held_out).squeeze(1)
        test = torch.nonzero(judged & held_out).squeeze(1)
        if holds[train].sum() < 2 or (~holds[train]).sum() < 2:
            print(f"| `{b.atom}` | {int(holds[judged].sum())}/{int(judged.sum())} | too few to probe |")
            continue
        cells = []
        for latent in latents.values():
            r = probe_pixels(obs, holds, train, test) if latent is None else probe(*latent, holds, train, test)
            cells.append(f"{r['f1']:.2f} (P {r['precision']:.2f}, R {r['recall']:.2f})")
        print(f"| `{b.atom}` | {int(holds[judged].sum())}/{int(judged.sum())} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    run = Path(sys.argv[1] if len(sys.argv) > 1 else "runs/ember")
    main(run, [Path(a) for a in sys.argv[2:]] or [run / "model.safetensors"])
