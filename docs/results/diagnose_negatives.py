"""Why the final-stage classifier of close-right-drawer misses true successes (docs/results.md).

Run from the repository root after training::

    python docs/results/diagnose_negatives.py [runs/ember]

Eight frames of every episode of D are encoded with the run's frozen encoder; three quarters
train two fresh classifier heads (the shipped architecture, 400 steps, balanced Eq. 3) for
``close-right-drawer/closed``: one with Eq. 3's negatives (all of D, as the paper), one with
privileged negatives (only frames where the drawer is truly open: the simulator labels them, so
this is a diagnosis and never training). On the held-out quarter it reports the recall on
frames where the drawer is truly closed and the false-positive rate on frames where it is open.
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

STAGE_EXAMPLES = Path("skills/close-right-drawer/examples/closed")
ATOM = "(opened right-drawer)"


def main(run: Path) -> None:
    torch.set_num_threads(1)
    torch.manual_seed(0)
    model, _ = checkpoint.load(run / "model.safetensors")
    store = EpisodeStore(run / "data")
    rng = np.random.default_rng(0)
    latents, closed = [], []
    for e in store.entries:
        truth = store.record(e.index)["truth"]
        picks = rng.choice(e.length + 1, size=8, replace=False)
        latents.append(model.encode(np.array(store.obs(e.index))[picks]))
        closed += [ATOM not in truth[i] for i in picks]
    z, shut = torch.cat(latents), torch.tensor(closed)
    examples = model.encode(load_examples(STAGE_EXAMPLES, len(model.cfg.cameras)))
    order = torch.randperm(len(z))
    train, test = order[: len(z) * 3 // 4], order[len(z) * 3 // 4 :]
    print(f"D frames: {len(z)}; with the right drawer closed: {shut.float().mean():.1%}")

    def fit(negative: torch.Tensor) -> dict[str, float]:
        head = LatentHead(z.shape[1], model.cfg.hidden, model.cfg.head_layers, with_action=False)
        opt = torch.optim.Adam(head.parameters(), 3e-4)
        pool = train[negative[train]]
        for _ in range(400):
            pos = examples[torch.randint(len(examples), (32,))]
            neg = z[pool[torch.randint(len(pool), (192,))]]
            loss = 0.5 * (
                F.binary_cross_entropy_with_logits(head(pos), torch.ones(32))
                + F.binary_cross_entropy_with_logits(head(neg), torch.zeros(192))
            )
            opt.zero_grad()
            loss.backward()  # type: ignore[no-untyped-call]
            opt.step()
        with torch.no_grad():
            fires = torch.sigmoid(head(z[test])) > 0.5
        c = shut[test]
        return {
            "recall_closed": round(float(fires[c].float().mean()), 3),
            "fpr_open": round(float(fires[~c].float().mean()), 3),
        }

    print("Eq. 3 negatives (all of D):", fit(torch.ones(len(z), dtype=torch.bool)))
    print("privileged negatives (frames with the drawer open):", fit(~shut))


if __name__ == "__main__":
    main(Path(sys.argv[1] if len(sys.argv) > 1 else "runs/ember"))
