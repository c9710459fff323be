"""The staged examples against the robot's frames, before any training (docs/results.md).

Run from the repository root after ``ember-tamp examples --skill NAME --count 100 --staged 70
--wander 30`` for the open and close skills::

    python docs/results/staged_examples.py RUN WEIGHTS

For each open and close skill's final stage this fits fresh heads by Eq. 3 exactly, on the
weights' frozen latent, with the examples on disk as positives, and as negatives either all
of D (the shipped rule, ``head_data: all``) or only the frames of the skill's own trajectories
in D (``head_data: skill``), three quarters of the episodes. It prints recall /
false-positive rate (F1) by the simulator's truth on the held-out quarter of the skill's own
episodes, of all of D, and on the ``eval grounding`` states (test objects). The learner's
inputs only; the truth only judges. RUN's D holds trajectories of every skill (the second
training's, say), so a skill's own frames are those of a learner, not of the oracle.
"""

from __future__ import annotations

import sys
from pathlib import Path

import torch

from ember_tamp.learning.dataset import EpisodeStore
from ember_tamp.skillspec import load_skills
from sim.examples import load_examples

sys.path.insert(0, str(Path(__file__).parent))
from probe_latent import encode
from pu_experiment import fit, labels, prepare, rates

SKILLS = (
    "close-cabinet", "close-left-drawer", "close-right-drawer", "open-cabinet", "open-left-drawer", "open-right-drawer",
)  # fmt: skip


def main(run: Path, weights: Path) -> None:
    torch.manual_seed(0)
    model, fr = prepare(run, weights)
    cfg = model.cfg
    skill_of = {e.index: e.skill for e in EpisodeStore(run / "data").entries}
    frame_skill = [skill_of[int(i)] for i in fr.episode]
    skills = load_skills()
    print("Recall / false-positive rate (F1): held-out own episodes · held-out D · eval-grounding states")
    print("| stage | negatives: all of D | negatives: the skill's own frames |")
    print("|---|---|---|")
    for name in SKILLS:
        spec = skills[name]
        stage = spec.stages[-1].name
        own = torch.tensor([s == name for s in frame_skill])
        z_pos = encode(model, load_examples(spec.examples_dir(stage), len(cfg.cameras)))
        judged, holds = labels(spec, fr.truth)
        a_judged, a_holds = labels(spec, fr.audit_truth)
        cells = []
        for negatives in (~fr.held_out, ~fr.held_out & own):
            head = fit(z_pos, fr.z[negatives], 0.0, cfg.hidden, cfg.head_layers)
            with torch.no_grad():
                fires, fires_audit = head(fr.z) > 0, head(fr.z_audit) > 0
            on_own = judged & fr.held_out & own
            on_d = judged & fr.held_out
            cells.append(
                f"{rates(fires[on_own], holds[on_own])} · {rates(fires[on_d], holds[on_d])} · "
                f"{rates(fires_audit[a_judged], a_holds[a_judged])}"
            )
        print(f"| {name}/{stage} | " + " | ".join(cells) + " |", flush=True)


if __name__ == "__main__":
    main(Path(sys.argv[1]), Path(sys.argv[2]))
