"""Can Eq. 1 keep an item's position? The shipped VAE refitted and probed (docs/results.md, "A seventeenth session").

Run from the repository root::

    python docs/results/vae_pilot.py RUN FRAMES.npz UPDATES FOREGROUND BETA OUT.pt [INIT.pt] [broadcast] \
        [--weighting rare]

Refits the shipped f_enc and f_dec (Eq. 1, batches of 64, Adam 3e-4; `losses.vae_loss`, its
moving pixels weighted 1 + FOREGROUND) on every episode of RUN's D (read-only) and the first
three quarters of the frames `item_probe.py` saved; the last quarter is never trained on. At the
start and every 250 updates it reads the item's and the hand's x, y back from z as
`item_probe.py` does (ridge regression and an MLP fitted on the frames' first three quarters,
read on the last), in cm. A diagnostic: the refitted VAE is saved to OUT.pt, never shipped.
INIT.pt (or `-`) continues from an earlier OUT.pt; `broadcast` replaces f_dec by a spatial
broadcast decoder (Watters et al. 2019: z tiled over the image with two coordinate channels,
then stride-1 convolutions), a decoder known to make a VAE keep objects' positions.
``--weighting rare`` (the eighteenth session) weighs a moving pixel by 1 + FOREGROUND times its
colour's rarity among the moving pixels of 1 024 frames of the same mix (`keypoint_pilot.rarity`:
small objects' colours rather than the arm's), instead of 1 + FOREGROUND.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np
import torch
from item_probe import mean_error, mlp_error, ridge_error
from keypoint_pilot import colour_share, rarity

from ember_tamp.learning import checkpoint, losses
from ember_tamp.learning.models import to_input


class BroadcastDecoder(torch.nn.Module):
    """p(s | z): z tiled over the 64 × 64 grid with x, y coordinates, then 3 × 3 convolutions."""

    def __init__(self, z_dim: int, out_channels: int, size: int = 64, width: int = 32) -> None:
        super().__init__()
        grid = torch.linspace(-1, 1, size)
        self.register_buffer("coords", torch.stack(torch.meshgrid(grid, grid, indexing="ij"))[None])
        layers: list[torch.nn.Module] = []
        c = z_dim + 2
        for _ in range(3):
            layers += [torch.nn.Conv2d(c, width, 3, 1, 1), torch.nn.ELU()]
            c = width
        self.net = torch.nn.Sequential(*layers, torch.nn.Conv2d(width, out_channels, 3, 1, 1))

    def forward(self, z: torch.Tensor) -> torch.Tensor:
        b, size = z.shape[0], self.coords.shape[-1]
        tiled = z[:, :, None, None].expand(b, z.shape[1], size, size)
        return torch.sigmoid(self.net(torch.cat([tiled, self.coords.expand(b, 2, size, size)], dim=1)))


def moving_pixels(x: torch.Tensor) -> torch.Tensor:
    """(N, C, 3, H, W) -> (N, C, 1, H, W): pixels off the batch's per-pixel median, as `losses.vae_loss` finds them."""
    return (x - x.median(dim=0, keepdim=True).values).abs().sum(2, keepdim=True) > losses.MOVING


def rare_vae_loss(
    model: torch.nn.Module, x: torch.Tensor, foreground: float, share: torch.Tensor
) -> dict[str, torch.Tensor]:
    """`losses.vae_loss` with each moving pixel weighted 1 + foreground · its colour's rarity."""
    n, c, h, w = x.shape
    x5 = x.view(n, c // 3, 3, h, w)
    weight = (1 + foreground * rarity(x5, moving_pixels(x5), share)).expand(-1, -1, 3, -1, -1).reshape(n, c, h, w)
    mu, logvar = model.f_enc(x)
    z = mu + torch.randn_like(mu) * (0.5 * logvar).exp()
    rec = (weight * (model.f_dec(z) - x) ** 2).sum(dim=(1, 2, 3)).mean()
    kl = (-0.5 * (1 + logvar - mu.pow(2) - logvar.exp()).sum(dim=1)).mean()
    return {"recon": rec, "kl": kl}


def main(
    run: Path,
    frames: str,
    updates: int,
    foreground: float,
    beta: float,
    out: str,
    init: str,
    decoder: str,
    weighting: str = "moving",
) -> None:
    torch.manual_seed(0)
    torch.set_num_threads(1)
    model = checkpoint.load(Path("weights/ember.safetensors"))[0]
    if decoder == "broadcast":
        model.f_dec = BroadcastDecoder(model.cfg.z_dim, 3 * len(model.cfg.cameras))
    if init != "-":
        state = torch.load(init)
        model.f_enc.load_state_dict(state["f_enc"])
        model.f_dec.load_state_dict(state["f_dec"])
    d = np.load(frames)
    pobs, item, hand = d["obs"], d["item"], d["ee"]
    n = len(item)
    cut = n * 3 // 4
    episodes = [
        np.load(p / "obs.npy", mmap_mode="r") for p in sorted((run / "data").iterdir()) if (p / "obs.npy").exists()
    ]
    index = [(e, t) for e, ep in enumerate(episodes) for t in range(len(ep))] + [(-1, t) for t in range(cut)]
    print(f"{len(index)} frames ({len(episodes)} episodes and {cut} of the probe's)", flush=True)
    params = [*model.f_enc.parameters(), *model.f_dec.parameters()]
    for q in params:
        q.requires_grad_(True)
    opt = torch.optim.Adam(params, 3e-4)
    rng = np.random.default_rng(0)

    def probe() -> str:
        with torch.no_grad():
            z = torch.cat([model.f_enc(to_input(pobs[j : j + 200]))[0] for j in range(0, n, 200)]).numpy()
        lams = (0.1, 1.0, 10.0, 100.0)
        return (
            f"item: ridge {ridge_error(z, item, cut, lams):.1f}, MLP {mlp_error(z, item, cut):.1f} "
            f"(the mean {mean_error(item, cut):.1f}); hand: ridge {ridge_error(z, hand, cut, lams):.1f}, "
            f"MLP {mlp_error(z, hand, cut):.1f}"
        )

    share = torch.zeros(512, dtype=torch.float64)
    if weighting == "rare":
        for _ in range(16):  # 16 batches of 64 frames of the training mix, each with its own median
            picks = [index[k] for k in rng.integers(0, len(index), 64)]
            x = to_input(np.stack([pobs[t] if e < 0 else episodes[e][t] for e, t in picks]))
            x5 = x.view(64, -1, 3, *x.shape[-2:])
            share += colour_share(x5, moving_pixels(x5)) / 16
    print(f"at the start ({init if init != '-' else 'the shipped VAE'}): {probe()}", flush=True)
    t0 = time.time()
    for u in range(1, updates + 1):
        picks = [index[k] for k in rng.integers(0, len(index), 64)]
        batch = np.stack([pobs[t] if e < 0 else episodes[e][t] for e, t in picks])
        x = to_input(batch)
        terms = (
            rare_vae_loss(model, x, foreground, share) if weighting == "rare" else losses.vae_loss(model, x, foreground)
        )
        loss = terms["recon"] + beta * terms["kl"]
        opt.zero_grad()
        loss.backward()
        opt.step()
        if u % 250 == 0:
            print(
                f"update {u} ({time.time() - t0:.0f} s): recon {terms['recon'].item():.0f}, "
                f"KL {terms['kl'].item():.1f}; {probe()}",
                flush=True,
            )
    torch.save({"f_enc": model.f_enc.state_dict(), "f_dec": model.f_dec.state_dict()}, out)


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    for name in ("run", "frames", "updates", "foreground", "beta", "out"):
        ap.add_argument(name)
    ap.add_argument("init", nargs="?", default="-")
    ap.add_argument("decoder", nargs="?", default="conv", choices=("conv", "broadcast"))
    ap.add_argument("--weighting", choices=("moving", "rare"), default="moving")
    a = ap.parse_args()
    main(
        Path(a.run), a.frames, int(a.updates), float(a.foreground), float(a.beta), a.out, a.init, a.decoder,
        a.weighting,
    )  # fmt: skip
