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

import numpy as np
import torch

from ember_tamp.grounding.audit import collect
from ember_tamp.learning import checkpoint
from ember_tamp.skillspec import load_skills

sys.path.insert(0, str(Path(__file__).parent))
from probe_latent import frames
from pu_experiment import final_stage_truth, fit, rates


def main(run: Path, weights: Path) -> None:
    torch.manual_seed(0)
    model, _ = checkpoint.load(weights)
    cfg = model.cfg
    obs, truth, episode = frames(run)
    with torch.no_grad():
        z = torch.cat([model.encode(obs[i : i + 256]) for i in range(0, len(obs), 256)])
    held_out = torch.from_numpy(episode % 4 == 3)

    class _Cams:
        cameras = cfg.cameras

    states = collect(_Cams(), "test", 0, 3)  # type: ignore[arg-type]
    with torch.no_grad():
        z_audit = model.encode(np.stack([s[0] for s in states]))
    print("| stage | share of D | Eq. 3, D's own positives | nnPU at that share |")
    print("|---|---|---|---|")
    for spec in load_skills().values():
        if spec.action.split("-")[0] not in ("open", "close", "place"):
            continue
        labels = [final_stage_truth(spec, t) for t in truth]
        judged = torch.tensor([x is not None for x in labels])
        holds = torch.tensor([bool(x) for x in labels])
        share = float(holds[judged & ~held_out].float().mean())
        a_labels = [final_stage_truth(spec, s[1]) for s in states]
        a_judged = torch.tensor([x is not None for x in a_labels])
        a_holds = torch.tensor([bool(x) for x in a_labels])
        cells = []
        for prior in (0.0, share):
            head = fit(z[judged & ~held_out & holds], z[~held_out], prior, cfg.hidden, cfg.head_layers)
            with torch.no_grad():
                d = rates(head(z)[judged & held_out] > 0, holds[judged & held_out])
                a = rates(head(z_audit)[a_judged] > 0, a_holds[a_judged])
            cells.append(f"{d} · {a}")
        print(f"| {spec.name}/{spec.stages[-1].name} | {share:.2f} | " + " | ".join(cells) + " |", flush=True)


if __name__ == "__main__":
    main(Path(sys.argv[1]), Path(sys.argv[2]))
