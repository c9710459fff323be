"""Does a VAE fitted on all of D keep the objects? Refit the encoder and decoder (docs/results.md).

Run from the repository root::

    python docs/results/refit_vae.py RUN INIT OUT BETA UPDATES [BATCH [FOREGROUND]]

The frozen-latent schedule fits the VAE on 16 random-action trajectories per skill (1 500
updates) and freezes it. This refits f_enc and f_dec by Eq. 1 on frames drawn from all of the
run's D (the robot's own data: no labels, nothing privileged), with KL weight ``BETA``,
starting from the weights ``INIT`` (a trained model: everything else in it is kept as it is),
and writes the model to ``OUT`` every 100 updates (atomically; a rerun resumes from ``OUT``).
``FOREGROUND`` > 0 weighs each pixel's squared error by 1 + FOREGROUND where it differs from
the batch's per-pixel median (``losses.vae_loss``, as ``recon_foreground`` does): the median of
64 frames from random episodes is the scene's static part, so the weight falls on what moves —
the arm, the drawers, the door and the items, which cover a few pixels of each camera.
``docs/results/probe_latent.py RUN OUT`` then measures what the new latent keeps.
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

import numpy as np
import torch

from ember_tamp.learning import checkpoint, losses
from ember_tamp.learning.dataset import EpisodeStore
from ember_tamp.learning.models import EmberModel, to_input

CHUNK = 100


def main(run: Path, init: Path, out: Path, beta: float, updates: int, batch: int, foreground: float) -> None:
    torch.manual_seed(0)
    source = out if out.exists() else init
    model, meta = checkpoint.load(source)
    if model.cfg.beta != beta:
        cfg = model.cfg.model_copy(update={"beta": beta})
        fresh = EmberModel(cfg)
        for stage in model.stages:
            fresh.add_stage(stage)
        fresh.load_state_dict(model.state_dict(), strict=True)
        model = fresh
    done = int(meta.get("vae_refit", {}).get("updates", 0)) if source == out else 0
    store = EpisodeStore(run / "data", readonly=True)
    params = [*model.f_enc.parameters(), *model.f_dec.parameters()]
    for p in params:
        p.requires_grad_(True)
    opt = torch.optim.Adam(params, lr=3e-4)
    rng = np.random.default_rng(done)
    t0 = time.perf_counter()
    while done < updates:
        totals = {"recon": 0.0, "kl": 0.0}
        for _ in range(CHUNK):
            x = to_input(store.sample_frames(batch, rng))
            vae = losses.vae_loss(model, x, foreground)
            rec, kl = vae["recon"], vae["kl"]
            opt.zero_grad(set_to_none=True)
            (rec + beta * kl).backward()  # type: ignore[no-untyped-call]
            opt.step()
            totals["recon"] += float(rec.detach()) / CHUNK
            totals["kl"] += float(kl.detach()) / CHUNK
        done += CHUNK
        kept = ("kind", "domain_sha256", "cameras", "input_shape", "stages", "config")
        extra = {k: v for k, v in meta.items() if k not in kept}
        extra["vae_refit"] = {"updates": done, "beta": beta, "batch": batch, "foreground": foreground}
        extra["vae_refit"] |= {"source": str(run), "init": str(init)}
        checkpoint.save(model, out, meta["domain_sha256"], extra)
        print(
            json.dumps(
                {
                    "updates": done,
                    **{k: round(v, 2) for k, v in totals.items()},
                    "seconds": round(time.perf_counter() - t0),
                }
            ),
            flush=True,
        )


if __name__ == "__main__":
    a = sys.argv[1:]
    batch, foreground = int(a[5]) if len(a) > 5 else 64, float(a[6]) if len(a) > 6 else 0.0
    main(Path(a[0]), Path(a[1]), Path(a[2]), float(a[3]), int(a[4]), batch, foreground)
