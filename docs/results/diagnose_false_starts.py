"""Where each skill's final-stage classifier fires on its own training trajectories.

Run from the repository root on a training run directory::

    python docs/results/diagnose_false_starts.py runs/ember

For every trajectory a skill collected in Algorithm 1 (the random-action pretraining data is
left out), the probability its final-stage classifier gives to the first three frames (the
skill's start: by the skill's preconditions its success does not hold there) and to the last
frame, split by whether the simulator says the trajectory succeeded. Median and 10th-90th
percentiles. A classifier whose start frames score above 0.5 stops the skill before it acts.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import torch

from ember_tamp.learning import checkpoint
from ember_tamp.learning.dataset import EpisodeStore
from ember_tamp.learning.trainer import skill_stages
from ember_tamp.skillspec import load_skills


def main(run: Path) -> None:
    torch.set_num_threads(1)
    model, _ = checkpoint.load(run / "model.safetensors")
    store = EpisodeStore(run / "data")
    final = {name: skill_stages(spec, model.cfg)[-1] for name, spec in load_skills().items()}
    pretrain = json.loads((run / "progress.json").read_text())["_pretrain"]
    first = sum(pretrain["trajectories"].values())
    rows: dict[str, dict[str, list[float]]] = {}
    for e in store.entries[first:]:
        info = store.record(e.index)["info"]
        obs = np.array(store.obs(e.index))[[0, 1, 2, -1]]
        p = model.success_prob(model.encode(obs, e.skill), final[e.skill]).numpy()
        r = rows.setdefault(e.skill, {"start": [], "success, last frame": [], "failure, last frame": []})
        r["start"] += [float(x) for x in p[:3]]
        r["success, last frame" if info["true"] else "failure, last frame"].append(float(p[3]))
    print("| skill | " + " | ".join(next(iter(rows.values()))) + " |")
    print("|---|---|---|---|")
    for skill, r in rows.items():
        cells = [
            f"{np.median(v):.2f} [{np.percentile(v, 10):.2f}, {np.percentile(v, 90):.2f}] (n = {len(v)})" if v else "—"
            for v in r.values()
        ]
        print(f"| {skill} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main(Path(sys.argv[1] if len(sys.argv) > 1 else "runs/ember"))
