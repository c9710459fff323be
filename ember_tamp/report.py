"""docs/results: the training record of a run and the plots of Tables 1 and 2.

``ember-tamp report`` writes ``training.json`` (per skill: trajectories, seconds, and the
ground-truth and classifier success of every collected trajectory) from a run directory, and
draws the PNGs from the committed JSON files, so the figures regenerate without the run.
Plotting needs matplotlib (the ``plots`` extra).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from ember_tamp.atomic import write_text
from ember_tamp.errors import BadInput, Problem


def training_summary(run: Path) -> dict[str, Any]:
    """Per skill: trajectories, wall-clock seconds, success per trajectory (truth and belief)."""
    path = run / "progress.json"
    if not path.exists():
        raise BadInput(Problem("no progress.json: not a training run directory", path))
    progress = json.loads(path.read_text())
    out: dict[str, Any] = {}
    for name, p in progress.items():
        if name == "_pretrain":
            out[name] = {
                "trajectories": sum(p["trajectories"].values()),
                "updates": p["updates"],
                "seconds": round(p["seconds"], 1),
            }
            continue
        out[name] = {
            "trajectories": p["trajectories"],
            "seconds": round(p["seconds"], 1),
            "done": p["done"],
            "truth": [int(x) for x in p["truth"]],
            "classifier": [int(x) for x in p["classifier"]],
        }
    return out


def write_training(run: Path, results: Path) -> Path:
    target = results / "training.json"
    write_text(target, json.dumps(training_summary(run), indent=1) + "\n")
    return target


def _moving(xs: list[int], k: int = 10) -> list[float]:
    return [sum(xs[max(0, i - k + 1) : i + 1]) / len(xs[max(0, i - k + 1) : i + 1]) for i in range(len(xs))]


def plot(results: Path) -> list[Path]:
    """Draw what the JSON files in ``results`` hold; return the PNGs written."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        raise BadInput(Problem("plotting needs matplotlib: pip install -e '.[plots]'")) from None
    written: list[Path] = []
    training = results / "training.json"
    if training.exists():
        data = {k: v for k, v in json.loads(training.read_text()).items() if not k.startswith("_")}
        cols = 4
        rows = (len(data) + cols - 1) // cols
        fig, axes = plt.subplots(rows, cols, figsize=(3.2 * cols, 2.4 * rows), sharey=True, squeeze=False)
        for ax, (name, d) in zip(axes.flat, data.items(), strict=False):
            x = list(range(1, len(d["truth"]) + 1))
            ax.plot(x, _moving(d["truth"]), label="ground truth")
            ax.plot(x, _moving(d["classifier"]), "--", label="own classifier")
            ax.set_title(name, fontsize=9)
            ax.set_ylim(-0.05, 1.05)
            ax.set_xlabel("trajectories collected", fontsize=8)
        for ax in list(axes.flat)[len(data) :]:
            ax.axis("off")
        axes.flat[0].legend(fontsize=7)
        fig.suptitle("Training: success of the collected trajectories (moving mean of 10, exploration on)")
        fig.tight_layout()
        written.append(_save(fig, results / "training.png"))
        plt.close(fig)
    for table, what in (("skills", "skill row"), ("tasks", "task")):
        path = results / f"{table}.json"
        if not path.exists():
            continue
        doc = json.loads(path.read_text())
        methods = list(doc)
        keys = sorted({k for m in methods for k in doc[m]})
        fig, ax = plt.subplots(figsize=(max(6.0, 0.55 * len(keys) * len(methods) / 2), 4))
        width = 0.8 / max(len(methods), 1)
        for j, m in enumerate(methods):
            ys = [doc[m][k]["successes"] / doc[m][k]["trials"] if k in doc[m] else 0.0 for k in keys]
            ax.bar([i + j * width for i in range(len(keys))], ys, width, label=m)
        ax.set_xticks([i + 0.4 - width / 2 for i in range(len(keys))], keys, rotation=60, ha="right", fontsize=7)
        ax.set_ylabel("success rate (ground truth)")
        ax.set_ylim(0, 1.05)
        ax.set_title(f"Success per {what}, novel test objects")
        ax.legend(fontsize=7)
        fig.tight_layout()
        written.append(_save(fig, results / f"{table}.png"))
        plt.close(fig)
    return written


def _save(fig: Any, path: Path) -> Path:
    import os
    import tempfile

    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".png")
    os.close(fd)
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, path)
    return path
