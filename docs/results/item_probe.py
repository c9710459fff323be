"""What the shared latent says of where an item is (docs/results.md, "A seventeenth session").

Run from the repository root::

    python docs/results/item_probe.py WEIGHTS ROW N OUT.npz [SPLIT]

N seeded starts of ROW (validation objects; or SPLIT's, from other seeds, so that no start
repeats a validation one), each followed by 0-24 uniformly random moves that drift down, the
hand open; the four cameras' frame, its latent z (the shipped encoder's mean) and
the simulator's truth of the item's and the hand's x, y (privileged: a measurement, never an
input of a skill) are saved to OUT.npz. Probes fitted on the first three quarters, read on the
last: ridge regression and an MLP on z, and ridge regression on the pixels (every other pixel),
beside predicting the training mean; mean horizontal error in cm; and the item's offset from the
hand on the frames with the hand within 10 cm of it. An OUT.npz that exists is read, not
collected again. (`cnn_probe.py` fits a CNN to the same frames; `vae_pilot.py` refits the VAE
and probes it the same way.)
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import torch

from ember_tamp.learning import checkpoint
from sim import samplers
from sim.scene import DeskScene

PIXEL_LAMBDAS = (10.0, 100.0, 1000.0, 10000.0)
DRIFT = np.array([4.0, 4.0, 4.0, 0.3, 0.0])  # cm, cm, cm, rad; the gripper stays open


def ridge_error(x: np.ndarray, y: np.ndarray, cut: int, lams: tuple[float, ...]) -> float:
    """The best held-out error (cm) of ridge regression over ``lams`` (kernel form when wide)."""
    mu, sd = x[:cut].mean(0), x[:cut].std(0) + 1e-6
    a = (x - mu) / sd
    y0 = y[:cut].mean(0)
    best = np.inf
    for lam in lams:
        if a.shape[1] > cut:
            w = a[:cut].T @ np.linalg.solve(a[:cut] @ a[:cut].T + lam * np.eye(cut), y[:cut] - y0)
        else:
            w = np.linalg.solve(a[:cut].T @ a[:cut] + lam * np.eye(a.shape[1]), a[:cut].T @ (y[:cut] - y0))
        best = min(best, 100 * float(np.linalg.norm(a[cut:] @ w + y0 - y[cut:], axis=1).mean()))
    return best


def mlp_error(x: np.ndarray, y: np.ndarray, cut: int, steps: int = 2000) -> float:
    """Held-out error (cm) of a two-layer MLP fitted to the first ``cut`` rows."""
    torch.manual_seed(0)
    mu, sd = x[:cut].mean(0), x[:cut].std(0) + 1e-6
    xt = torch.tensor((x - mu) / sd, dtype=torch.float32)
    yt = torch.tensor(y - y[:cut].mean(0), dtype=torch.float32) * 10
    net = torch.nn.Sequential(
        torch.nn.Linear(x.shape[1], 256),
        torch.nn.ReLU(),
        torch.nn.Linear(256, 256),
        torch.nn.ReLU(),
        torch.nn.Linear(256, 2),
    )
    opt = torch.optim.Adam(net.parameters(), 1e-3, weight_decay=1e-4)
    for _ in range(steps):
        i = torch.randint(0, cut, (64,))
        loss = ((net(xt[i]) - yt[i]) ** 2).mean()
        opt.zero_grad()
        loss.backward()
        opt.step()
    with torch.no_grad():
        return 10 * float((net(xt[cut:]) - yt[cut:]).norm(dim=1).mean())


def mean_error(y: np.ndarray, cut: int) -> float:
    return 100 * float(np.linalg.norm(y[:cut].mean(0) - y[cut:], axis=1).mean())


def main(weights: Path, row: str, n: int, out: Path, split: str = "val") -> None:
    torch.set_num_threads(1)
    if out.exists():
        d = np.load(out)
        report(row, d["obs"], d["z"], d["item"], d["ee"])
        return
    model = checkpoint.load(weights)[0]
    other = [] if split == "val" else [sum(map(ord, split))]  # validation keeps its seeds; others draw apart
    rng = np.random.default_rng([5, *other])
    obs, z, item, hand = [], [], [], []
    with DeskScene(cameras=tuple(model.cfg.cameras)) as scene:
        for i in range(n):
            samplers.sample_skill(scene, row, np.random.default_rng([99, i, *other]), split)
            for _ in range(int(rng.integers(0, 25))):
                a = rng.uniform(-1, 1, 5) * DRIFT
                a[2] -= 1.5
                scene.step(a)
            o = scene.render()
            obs.append(o)
            with torch.no_grad():
                z.append(model.encode(o[None])[0].numpy())
            item.append(scene.pose(next(iter(scene.items.values())).body)[0][:2])
            hand.append(scene.ee_pose()[0][:2])
    o_, z_, item_, hand_ = np.asarray(obs), np.asarray(z), np.asarray(item), np.asarray(hand)
    np.savez(out, obs=o_, z=z_, item=item_, ee=hand_)
    report(row, o_, z_, item_, hand_)


def report(row: str, o_: np.ndarray, z_: np.ndarray, item_: np.ndarray, hand_: np.ndarray) -> None:
    n = len(z_)
    cut = n * 3 // 4
    pixels = o_[..., ::2, ::2, :].reshape(n, -1).astype(np.float32) / 255.0
    print(f"{row}: {n} frames, {n - cut} held out; z has {z_.shape[1]} dimensions")
    for name, y in (("item", item_), ("hand", hand_)):
        print(
            f"{name} x, y: predict the mean {mean_error(y, cut):.1f} cm; ridge on z "
            f"{ridge_error(z_, y, cut, (0.1, 1, 10, 100)):.1f}; MLP on z {mlp_error(z_, y, cut):.1f}"
            + (
                f"; ridge on the pixels {ridge_error(pixels, y, cut, (10, 100, 1000, 10000)):.1f}"
                if name == "item"
                else ""
            )
        )

    offset = item_ - hand_
    near = np.flatnonzero(np.linalg.norm(offset, axis=1) < 0.10)
    train, test = near[near < cut], near[near >= cut]
    rows = np.concatenate([train, test])
    print(
        f"item - hand offset, hand within 10 cm ({len(train)} training, {len(test)} held-out frames): "
        f"predict the mean {mean_error(offset[rows], len(train)):.1f} cm; ridge on z "
        f"{ridge_error(z_[rows], offset[rows], len(train), (0.1, 1, 10, 100)):.1f}"
    )


if __name__ == "__main__":
    a = sys.argv[1:]
    main(Path(a[0]), a[1], int(a[2]), Path(a[3]), a[4] if len(a) > 4 else "val")
