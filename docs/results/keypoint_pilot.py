"""An unsupervised keypoint autoencoder, probed for the item's position (docs/results.md, "An eighteenth session").

Run from the repository root, on the frames `item_probe.py` saved::

    python docs/results/keypoint_pilot.py FRAMES.npz STEPS [--k K] [--sigma S] [--weighting moving|rare] [--png OUT]

Each camera's 64x64 image goes through a small CNN to K heatmaps; a spatial soft-argmax turns
each into a point (x, y in [-1, 1]). The points are drawn back as Gaussian blobs (16x16) and a
decoder renders the image from the blobs, added to a learned background of the camera's own
(Jakab et al. 2018, "Unsupervised learning of object landmarks through conditional image
generation"; Finn et al. 2016's spatial autoencoder without its linear decoder). The loss is
the squared pixel error with pixels that differ from the training mean (by 0.1 in a channel)
weighted x 20 (``moving``), or x 20 times their colour's rarity among such pixels (``rare``:
512 colour bins, 1/sqrt of a bin's share, normalised to a mean of 1 and clipped at 30), so
the points spend themselves on what moves, or on what moves and is rarely seen: small
objects rather than the arm. Fitted on the first three quarters of the frames' **pixels only**
(batches of 16 frames, Adam 1e-3); every 500 steps the 4 x K points of every frame are probed
for the item's and the hand's x, y as `item_probe.py` probes z (ridge on the first three
quarters, read on the last; mean horizontal error in cm beside predicting the mean). The labels
are privileged: a measurement, never the autoencoder's input or loss. ``--png`` writes four
held-out frames and their reconstructions.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import torch
from torch import nn

sys.path.insert(0, str(Path(__file__).parent))
from item_probe import mean_error, mlp_error, ridge_error

GRID = 16
MOVING = 20.0
BATCH = 16


def conv(cin: int, cout: int, stride: int = 1) -> list[nn.Module]:
    return [nn.Conv2d(cin, cout, 3, stride, 1), nn.GroupNorm(8, cout), nn.ReLU()]


class Keypoints(nn.Module):
    def __init__(self, k: int, cams: int, sigma: float = 0.08) -> None:
        super().__init__()
        self.k, self.sigma = k, sigma  # sigma: the blobs' width, in units of the [-1, 1] image
        self.enc = nn.Sequential(
            nn.Conv2d(3, 16, 5, 2, 2), nn.ReLU(), *conv(16, 32, 2), *conv(32, 32), nn.Conv2d(32, k, 1),
        )  # fmt: skip
        self.dec = nn.Sequential(
            *conv(k, 32), nn.Upsample(scale_factor=2), *conv(32, 16), nn.Upsample(scale_factor=2),
            nn.Conv2d(16, 3, 3, 1, 1),
        )  # fmt: skip
        self.background = nn.Parameter(torch.zeros(cams, 3, 64, 64))
        lin = torch.linspace(-1, 1, GRID)
        self.register_buffer("gy", lin.view(1, 1, GRID, 1).expand(1, 1, GRID, GRID).clone())
        self.register_buffer("gx", lin.view(1, 1, 1, GRID).expand(1, 1, GRID, GRID).clone())

    def points(self, x: torch.Tensor) -> torch.Tensor:
        """(B, 3, 64, 64) -> (B, K, 2): the soft-argmax of each heatmap."""
        h = self.enc(x)
        p = torch.softmax(h.flatten(2), -1).view_as(h)
        return torch.stack([(p * self.gx).sum((2, 3)), (p * self.gy).sum((2, 3))], -1)

    def forward(self, x: torch.Tensor, cam: torch.Tensor) -> torch.Tensor:
        pts = self.points(x)
        d2 = (self.gx - pts[..., 0, None, None]) ** 2 + (self.gy - pts[..., 1, None, None]) ** 2
        blobs = torch.exp(-d2 / (2 * self.sigma**2))
        return self.dec(blobs) + self.background[cam]


def colour_codes(x: torch.Tensor) -> torch.Tensor:
    """(..., 3, H, W) floats in [0, 1] -> (..., 1, H, W): one of 512 colour bins (8 per channel)."""
    q = (x * 7.999).long()
    return q[..., 0:1, :, :] * 64 + q[..., 1:2, :, :] * 8 + q[..., 2:3, :, :]


def colour_share(x: torch.Tensor, moving: torch.Tensor) -> torch.Tensor:
    """(512,): each colour bin's share of the moving pixels of ``x`` (..., 3, H, W)."""
    return torch.bincount(colour_codes(x)[moving], minlength=512).double() / max(int(moving.sum()), 1)


def rarity(x: torch.Tensor, moving: torch.Tensor, share: torch.Tensor) -> torch.Tensor:
    """1/sqrt of a moving pixel's colour share, normalised to a mean of 1 over them, clipped at 30; 0 elsewhere."""
    rare = (share[colour_codes(x)] + 1e-4).rsqrt().float() * moving
    return (rare / rare[moving].mean()).clamp(max=30)


def pixel_weights(obs: torch.Tensor, mean: torch.Tensor, weighting: str) -> torch.Tensor:
    """(N, C, 1, 64, 64): each pixel's weight in the loss, from the pixels alone."""
    moving = (obs - mean).abs().amax(2, keepdim=True) > 0.1
    if weighting == "moving":
        return 1 + MOVING * moving.float()
    return 1 + MOVING * rarity(obs, moving, colour_share(obs, moving))


def main(path: str, steps: int, k: int, sigma: float, weighting: str, png: Path | None) -> None:
    torch.manual_seed(0)
    torch.set_num_threads(1)
    d = np.load(path)
    obs = torch.tensor(d["obs"]).permute(0, 1, 4, 2, 3).float() / 255.0  # (N, C, 3, 64, 64)
    n, cams = obs.shape[:2]
    cut = n * 3 // 4
    mean = obs[:cut].mean(0)
    net = Keypoints(k, cams, sigma)
    with torch.no_grad():
        net.background.copy_(mean)
    opt = torch.optim.Adam(net.parameters(), 1e-3)
    weights = pixel_weights(obs[:cut], mean, weighting)
    cam_ids = torch.arange(cams).repeat(BATCH)
    for y, name in ((d["item"], "item"), (d["ee"], "hand")):
        print(f"{name}: predict the mean {mean_error(y, cut):.1f} cm", flush=True)
    for step in range(1, steps + 1):
        i = torch.randint(0, cut, (BATCH,))
        target = obs[i].flatten(0, 1)
        loss = (weights[i].flatten(0, 1) * (net(target, cam_ids) - target) ** 2).mean()
        opt.zero_grad()
        loss.backward()
        opt.step()
        if step % 500 == 0:
            with torch.no_grad():
                pts = torch.cat([net.points(obs[j : j + 100].flatten(0, 1)) for j in range(0, n, 100)])
            f = pts.view(n, -1).numpy()
            print(
                f"step {step}: loss {float(loss.detach()):.4f}; item: ridge on the points "
                f"{ridge_error(f, d['item'], cut, (0.1, 1, 10, 100)):.1f} cm, MLP {mlp_error(f, d['item'], cut):.1f}; "
                f"hand: ridge {ridge_error(f, d['ee'], cut, (0.1, 1, 10, 100)):.1f}",
                flush=True,
            )

    if png is not None:  # four held-out frames (the cameras side by side), then their reconstructions
        import imageio.v3 as iio

        with torch.no_grad():
            x = obs[n - 4 :].flatten(0, 1)
            rec = net(x, torch.arange(cams).repeat(4)).clamp(0, 1)
        rows = [torch.cat(list(t.view(4, cams, 3, 64, 64)[i]), -1) for t in (x, rec) for i in range(4)]
        iio.imwrite(png, (torch.cat(rows, -2).permute(1, 2, 0).numpy() * 255).astype(np.uint8))


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("frames")
    ap.add_argument("steps", type=int)
    ap.add_argument("--k", type=int, default=10)
    ap.add_argument("--sigma", type=float, default=0.08)
    ap.add_argument("--weighting", choices=("moving", "rare"), default="moving")
    ap.add_argument("--png", type=Path)
    a = ap.parse_args()
    main(a.frames, a.steps, a.k, a.sigma, a.weighting, a.png)
