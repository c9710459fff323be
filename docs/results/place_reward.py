"""What a place skill's stage classifiers and value heads read of the item in the fingers.

See docs/results.md, "A fifteenth session".

Run from the repository root::

    python docs/results/place_reward.py WEIGHTS RUN SKILL

On SKILL's own trajectories in RUN's D, frames are grouped by the simulator's truth recorded
beside D (used only to group them, never by a model): *held* (the item in the fingers) and
*released* (the item out of them, not yet where the skill puts it), each split by where the
trajectory started (at the site, where the training reset leaves the arm over the drawer or
door, or at home; told apart by the first frame's left-shoulder view, identical at every home
start, against the median first frame, which is the home view where most starts are at home: the
skill's random-action episodes start there, as do about half its trajectories with
``reset_start: 0.5``), and *placed* (the item resting where the skill puts it, the fingers empty). For each
group and each stage: how many frames, the mean of the stage's classifier probability, the share
of frames it calls a success (> 0.5), and the mean of the stage's value head V^k (what the fast
MPC mode scores a rolled-out latent by). If the first stage ("the held object above the site")
reads a frame over the site with the item gone as it reads one with the item held, neither its
reward nor its value can tell the skill to keep the item on the way.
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
from ember_tamp.skillspec import SkillSpec, load_skills
from sim.stages import atom_matches


def truth_labels(spec: SkillSpec, truth: list[list[str]]) -> tuple[np.ndarray, np.ndarray]:
    """Per frame of one episode's recorded truth: the item held, and the skill's final stage holding.

    The final stage is read from its own ``when`` lines (a place skill's are all ``holds``/``not``
    of atoms: ``holds (at ? left-drawer)``, ``not (grasped robot)``), as ``sim.stages`` reads them.
    """
    when = spec.stages[-1].when
    if not all(line.split(" ", 1)[0] in ("holds", "not") for line in when):
        raise SystemExit(f"{spec.name}'s final stage is not about atoms alone: {list(when)}")
    lines = [(line.startswith("holds"), line.split(" ", 1)[1]) for line in when]
    frames = [frozenset(atoms) for atoms in truth]
    held = np.array([atom_matches("(grasped robot)", atoms) for atoms in frames])
    final = np.array([all(atom_matches(atom, atoms) == wanted for wanted, atom in lines) for atoms in frames])
    return held, final


@torch.no_grad()
def main(weights: Path, run: Path, skill: str) -> dict[str, dict[str, object]]:
    torch.set_num_threads(1)
    model, _ = checkpoint.load(weights)
    spec = load_skills(Path("skills"))[skill]
    stages = skill_stages(spec, model.cfg)
    D = EpisodeStore(run / "data", readonly=True)
    episodes = [e for e in D.entries if e.skill == skill]
    first = np.stack([np.asarray(D.obs(e.index)[0, 1], dtype=np.float32) for e in episodes])
    home = np.abs(first - np.median(first, axis=0)).mean(axis=(1, 2, 3)) < 1.0
    groups: dict[str, list[torch.Tensor]] = {}
    for e, at_home in zip(episodes, home, strict=True):
        held, placed = truth_labels(spec, D.record(e.index)["truth"])
        released = ~held & ~placed
        z = model.encode(np.asarray(D.obs(e.index)), spec.name)
        start = "home" if at_home else "site"
        for name, mask in ((f"held, {start} start", held), (f"released, {start} start", released), ("placed", placed)):
            if mask.any():
                groups.setdefault(name, []).append(z[torch.from_numpy(mask)])
    out: dict[str, dict[str, object]] = {}
    for name, zs in sorted(groups.items()):
        z = torch.cat(zs)
        row: dict[str, object] = {"frames": len(z)}
        for stage in stages:
            p = model.success_prob(z, stage)
            row[stage.split("/")[-1]] = {
                "p": round(float(p.mean()), 3),
                "fires": round(float((p > 0.5).float().mean()), 3),
                "V": round(float(model.V(stage)(z).mean()), 3),
            }
        out[name] = row
    return out


if __name__ == "__main__":
    a = sys.argv[1:]
    print(json.dumps(main(Path(a[0]), Path(a[1]), a[2]), indent=1))
