"""docs/results: the training record of a run and the plots of Tables 1 and 2.

``ember-tamp report`` writes ``training.json`` (per skill: trajectories, seconds, and the
ground-truth and classifier success of every collected trajectory) from a run directory, and
draws the PNGs from the committed JSON files, so the figures regenerate without the run. It also
rewrites the generated blocks of docs/results.md: Tables 1 and 2 from the JSON files, and the
shipped weights' training record (per skill: the run it came from, trajectories, minutes) from
the metadata the weights carry, so neither drifts from what it summarises.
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
        cols = min(4, max(1, len(data)))  # a run of one skill draws one panel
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
        title = "Training: success of the collected trajectories (moving mean of 10, exploration on)"
        fig.suptitle(title if cols > 2 else title.replace(" (", "\n("), fontsize=None if cols > 2 else 10)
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
TRAINING_BEGIN = "<!-- BEGIN generated by `ember-tamp report` from the shipped weights: do not edit by hand -->"
TRAINING_END = "<!-- END generated from the shipped weights -->"
SKILL_METHODS = ("ember", "ember-no-dynamics", "ember-no-vae", "bee", "ember-skill-reward", "random", "oracle")
TASK_METHODS = ("ember", "ember-no-dynamics", "ember-no-vae", "bee", "ember-no-replan", "oracle", "oracle-grounded")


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


def shipped_training(weights: Path, results: Path) -> str:
    """The shipped weights' training record in Markdown, read from their own metadata.

    Per skill: the run its heads and f_T came from (a graft names its donor run; the others are
    the base run's) and any stage's classifier taken from another (``export --classifiers-from``),
    trajectories collected, minutes of its per-skill phase, and its Table 1
    ``ember`` rows from ``skills.json``; then the shared pretraining and the totals.
    """
    from ember_tamp.learning.checkpoint import read_metadata

    record: dict[str, Any] = read_metadata(weights).get("training", {})
    doc = json.loads((results / "skills.json").read_text()) if (results / "skills.json").exists() else {}
    lines = [
        f"**The shipped weights' training** (the record `{weights.as_posix()}` carries; "
        "Table 1's `ember` rows, novel test objects)",
        "",
        "| skill | trained in | trajectories | minutes | Table 1 (`ember`) |",
        "|---|---|---|---|---|",
    ]
    skills = {k: v for k, v in sorted(record.items()) if not k.startswith("_")}
    for name, r in skills.items():
        where = f"`{r['run']}`" if r.get("run") else "the base run"
        for stage, source in sorted(r.get("classifiers_from", {}).items()):  # export --classifiers-from
            where += f"; classifier `{stage}` from `{source}`"
        lines.append(
            f"| {name} | {where} | {r.get('trajectories', '—')} | {r.get('seconds', 0.0) / 60:.1f} | "
            f"{_ember_rows(doc, name)} |"
        )
    if "_pretrain" in record:
        pre = record["_pretrain"]
        lines.append(
            f"| *shared pretraining* (VAE and f_T on random actions) | the base run | {pre.get('trajectories', '—')} "
            f"| {pre.get('seconds', 0.0) / 60:.1f} | |"
        )
    total = sum(r.get("trajectories", 0) for r in skills.values())
    minutes = sum(r.get("seconds", 0.0) for r in skills.values()) / 60
    lines.append(f"| **the {len(skills)} skills** | | {total} | {minutes:.1f} | |")
    return "\n".join(lines) + "\n"


def _ember_rows(doc: dict[str, Any], skill: str) -> str:
    """A skill's Table 1 rows for ``ember`` ("single 2/20, clutter 0/20" for a grasp), or —."""
    cells = []
    for key in sorted(doc.get("ember", {})):
        name, _, variant = key.partition("/")
        if name == skill:
            cells.append(f"{variant} {_cell(doc, 'ember', key)}".strip())
    return ", ".join(cells) or "—"


def _fill(text: str, begin: str, end: str, body: str) -> str | None:
    """``text`` with what lies between ``begin`` and ``end`` replaced by ``body``; None without that block."""
    if begin not in text or end not in text:
        return None
    head, rest = text.split(begin, 1)
    _, tail = rest.split(end, 1)
    return head + begin + "\n" + body + end + tail


def write_tables(results: Path, page: Path, weights: Path | None = None) -> bool:
    """Rewrite the generated blocks of ``page``; False if it holds none of them.

    Tables 1 and 2 always; the training record of ``weights``, when given and the page has its block.
    """
    if not page.exists():
        return False
    text = page.read_text()
    tables_done = _fill(text, BEGIN, END, tables(results))
    text = tables_done or text
    record_done = None
    if weights is not None and TRAINING_BEGIN in text:
        record_done = _fill(text, TRAINING_BEGIN, TRAINING_END, shipped_training(weights, results))
    if tables_done is None and record_done is None:
        return False
    write_text(page, record_done or text)
    return True


def _save(fig: Any, path: Path) -> Path:
    write_via(path, lambda tmp: fig.savefig(tmp, dpi=110), suffix=".png")
    return path
