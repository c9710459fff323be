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

from ember_tamp.atomic import write_text, write_via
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
        truth, belief = [int(x) for x in p["truth"]], [int(x) for x in p["classifier"]]
        both = sum(t and b for t, b in zip(truth, belief, strict=True))
        out[name] = {
            "trajectories": p["trajectories"],
            "seconds": round(p["seconds"], 1),
            "done": p["done"],
            "true_successes": sum(truth),
            "believed_successes": sum(belief),
            # How well the skill's own final-stage classifier (its reward and stopping rule)
            # saw the true outcome of the trajectories it was trained on.
            "classifier_recall": round(both / sum(truth), 3) if sum(truth) else None,
            "classifier_precision": round(both / sum(belief), 3) if sum(belief) else None,
            "truth": truth,
            "classifier": belief,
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
        fig, ax = plt.subplots(figsize=(min(14.0, max(6.0, 0.55 * len(keys) * len(methods) / 2)), 4.5))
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


BEGIN = "<!-- BEGIN generated by `ember-tamp report`: do not edit by hand -->"
END = "<!-- END generated -->"
SKILL_METHODS = ("ember", "ember-no-dynamics", "ember-no-vae", "bee", "ember-skill-reward", "random", "oracle")
TASK_METHODS = ("ember", "ember-no-dynamics", "ember-no-vae", "bee", "ember-no-replan", "oracle")


def _cell(doc: dict[str, Any], method: str, key: str) -> str:
    r = doc.get(method, {}).get(key)
    if r is None:
        return "—"
    return f"{r['successes']}/{r['trials']}"


def tables(results: Path) -> str:
    """Tables 1 and 2 in Markdown: ours (successes/trials) beside the paper's (out of 20)."""
    paper = json.loads((results / "paper.json").read_text()) if (results / "paper.json").exists() else {}
    lines: list[str] = []
    for name, methods, title in (
        ("skills", SKILL_METHODS, "Table 1: skills"),
        ("tasks", TASK_METHODS, "Table 2: tasks"),
    ):
        path = results / f"{name}.json"
        doc = json.loads(path.read_text()) if path.exists() else {}
        ref = paper.get(name, {})
        keys = list(ref) or sorted({k for m in doc.values() for k in m})
        lines += [f"**{title}** (ours on novel test objects, successes/trials; paper in brackets, out of 20)", ""]
        lines.append("| " + " | ".join(["row", *methods]) + " |")
        lines.append("|" + "---|" * (len(methods) + 1))
        for key in keys:
            cells = []
            for m in methods:
                theirs = ref.get(key, {}).get(m)
                cells.append(_cell(doc, m, key) + (f" [{theirs}]" if theirs is not None else ""))
            lines.append(f"| {key} | " + " | ".join(cells) + " |")
        lines.append("")
    return "\n".join(lines)


def write_tables(results: Path, page: Path) -> bool:
    """Replace the generated block of ``page`` with fresh tables; False if it has no block."""
    if not page.exists():
        return False
    text = page.read_text()
    if BEGIN not in text or END not in text:
        return False
    head, rest = text.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    write_text(page, head + BEGIN + "\n" + tables(results) + END + tail)
    return True


def _save(fig: Any, path: Path) -> Path:
    write_via(path, lambda tmp: fig.savefig(tmp, dpi=110), suffix=".png")
    return path
