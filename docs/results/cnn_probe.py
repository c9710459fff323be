"""A CNN fitted to an item's x, y from the four cameras' pixels (docs/results.md, "A seventeenth session").

Run from the repository root, on the frames `item_probe.py` saved::

    python docs/results/cnn_probe.py FRAMES.npz STEPS [item|ee]

Fitted on the first three quarters of the frames (batches of 32, Adam 3e-4), read on the last
quarter every 500 steps: the mean horizontal error in cm, beside predicting the training mean.
What the pixels allow a supervised reader (privileged labels: a ceiling, never a skill's input).
"""

from __future__ import annotations

import sys

import numpy as np
import torch


def block(cin: int, cout: int) -> list[torch.nn.Module]:
    return [torch.nn.Conv2d(cin, cout, 3, 1, 1), torch.nn.GroupNorm(8, cout), torch.nn.ReLU(), torch.nn.MaxPool2d(2)]


def main(path: str, steps: int, which: str) -> None:
    torch.manual_seed(0)
    torch.set_num_threads(1)
    d = np.load(path)
    n = len(d[which])
    cut = n * 3 // 4
    x = torch.tensor(d["obs"]).permute(0, 1, 4, 2, 3).reshape(n, -1, 64, 64).float() / 255.0
    x = x - x[:cut].mean(0, keepdim=True)
    y = torch.tensor(d[which], dtype=torch.float32)
    ym, ys = y[:cut].mean(0), y[:cut].std(0)
    net = torch.nn.Sequential(
        *block(x.shape[1], 32), *block(32, 64), *block(64, 64), *block(64, 128), torch.nn.Flatten(),
        torch.nn.Linear(128 * 16, 256), torch.nn.ReLU(), torch.nn.Linear(256, 2),
    )  # fmt: skip
    opt = torch.optim.Adam(net.parameters(), 3e-4)
    print(f"{which}: predict the mean {100 * float((ym - y[cut:]).norm(dim=1).mean()):.1f} cm", flush=True)
    for step in range(1, steps + 1):
        i = torch.randint(0, cut, (32,))
        loss = ((net(x[i]) - (y[i] - ym) / ys) ** 2).mean()
        opt.zero_grad()
        loss.backward()
        opt.step()
        if step % 500 == 0:
            with torch.no_grad():
                pred = torch.cat([net(x[j : j + 250]) for j in range(cut, n, 250)]) * ys + ym
            print(f"step {step}: held-out {100 * float((pred - y[cut:]).norm(dim=1).mean()):.1f} cm", flush=True)


if __name__ == "__main__":
    a = sys.argv[1:]
    main(a[0], int(a[1]), a[2] if len(a) > 2 else "item")
