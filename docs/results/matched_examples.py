"""What Eq. 3 could do with examples drawn like the robot's own frames (docs/results.md).

Run from the repository root after training::

    python docs/results/matched_examples.py RUN WEIGHTS

For each open, close and place skill, the final-stage classifier is fitted on the weights'
latent with *positives taken from D itself*: frames of three quarters of D's episodes where the
simulator says the stage holds, a sample of exactly the distribution the robot sees. Negatives
are D, as in Eq. 3 (and, second, D read as unlabelled with the true share as prior). Recall /
false-positive rate (F1) on the held-out episodes and on the ``eval grounding`` states. The
positives are chosen by privilege, so this is a diagnosis of how far the example images are
from the robot's frames, never a way to train.
"""

from __future__ import annotations

import sys
from pathlib import Path

import torch

from ember_tamp.skillspec import load_skills

sys.path.insert(0, str(Path(__file__).parent))
from pu_experiment import fit, judge, labels, prepare


def main(run: Path, weights: Path) -> None:
    torch.manual_seed(0)
    model, fr = prepare(run, weights)
    cfg = model.cfg
    print("| stage | share of D | Eq. 3, D's own positives | nnPU at that share |")
    print("|---|---|---|---|")
    for spec in load_skills().values():
        if spec.action.split("-")[0] not in ("open", "close", "place"):
            continue
        judged, holds = labels(spec, fr.truth)
        train = judged & ~fr.held_out
        share = float(holds[train].float().mean())
        cells = [judge(fit(fr.z[train & holds], fr.z[~fr.held_out], p, cfg.hidden, cfg.head_layers), spec, fr)
                 for p in (0.0, share)]  # fmt: skip
        print(f"| {spec.name}/{spec.stages[-1].name} | {share:.2f} | " + " | ".join(cells) + " |", flush=True)


if __name__ == "__main__":
    main(Path(sys.argv[1]), Path(sys.argv[2]))
