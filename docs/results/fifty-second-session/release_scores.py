"""What Eq. 5 scores for letting go against holding over the cup (the fifty-second session).

On an insert-marker run's own training frames where the marker is held over the holder (its
``over-holder`` stage truly holds, by D's stored truth, for this report only; the command last
executed shut), draws Eq. 5's candidates as the skill's MPC does (fast mode: V at f_T's z_{t+L},
with the candidate's last command as the memory) under the latch, and splits them by their last
command: the best score of a candidate that lets go against the best of one that holds, and
whether the best candidate, the one Eq. 5 executes the first action of, lets go at its first
step (with ``gripper_steps: one`` every candidate holds its first command for its L steps; the
skill file's setting, or ``one`` as a fourth argument). Run from the repository root:
    python docs/results/fifty-second-session/release_scores.py RUN SKILL_FILE [FRAMES [one]]
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import torch

from ember_tamp.learning import checkpoint
from ember_tamp.learning.dataset import EpisodeStore
from ember_tamp.learning.models import ActionSpace, append_memory
from ember_tamp.learning.trainer import skill_config, skill_stages
from ember_tamp.skillspec import load_skill

SKILL = "insert-marker"


def main(run: Path, skill_file: Path, limit: int, one: bool) -> None:
    torch.set_num_threads(1)
    model, meta = checkpoint.load(run / "model.safetensors")
    spec = load_skill(skill_file)
    cfg = skill_config(spec, model.cfg)
    stage = skill_stages(spec, cfg)[-1]  # the stage the skill works on over the holder
    D = EpisodeStore(run / "data", readonly=True)
    random_ones = meta.get("config", {}).get("pretrain_trajectories", 0)
    own = [e.index for e in D.entries if e.skill == SKILL][random_ones:]
    space, g = ActionSpace(), torch.Generator().manual_seed(0)
    m0, L = cfg.mpc.m0, cfg.mpc.L
    hold = one or cfg.mpc.gripper_steps == "one"
    rows = []
    for i in own:
        rec = D.record(i)
        acts = np.load(run / "data" / f"{i:06d}" / "steps.npz")["actions"]
        memory = np.concatenate([[rec["info"].get("grip", 1.0)], acts[:, 4]])
        over = [t for t, s in enumerate(rec["info"]["stages"]) if "over-holder" in s and memory[t] > 0.5]
        if not over:
            continue
        obs = np.array(D.obs(i))[over]
        with torch.no_grad():
            z = model.encode(obs, SKILL)
            for k in range(len(over)):
                seqs = space.sample_sequences(
                    m0, L, cfg.mpc.gripper_keep, 1.0, g, hold, fixed_wrist=cfg.mpc.wrist == "fixed"
                )
                space.latch(seqs, 1.0)
                a = space.normalize(seqs)
                z_L = model.dynamics(stage).rollout(z[k : k + 1].expand(m0, -1), a)[:, -1]
                score = model.V(stage)(append_memory(z_L, a[:, -1, 4])).ravel()
                let_go = seqs[:, -1, 4] < 0.5
                if let_go.any() and (~let_go).any():
                    first_open = bool(seqs[int(score.argmax()), 0, 4] < 0.5)
                    rows.append((float(score[let_go].max()), float(score[~let_go].max()), first_open))
        if len(rows) >= limit:
            break
    best_open, best_hold, first_open = (np.array(c) for c in zip(*rows, strict=True))
    how = "one command held over each" if hold else "commands drawn step by step"
    print(f"{run}: {len(rows)} frames held over the holder, {m0} candidates of {L} steps each, {how} (stage {stage})")
    print(f"  best letting-go candidate {np.median(best_open):.3f} median, best holding one {np.median(best_hold):.3f}")
    print(f"  a letting-go candidate scores best on {np.mean(best_open > best_hold):.3f} of the frames")
    print(f"  the best candidate lets go at its first step (the command executed) on {np.mean(first_open):.3f}")


if __name__ == "__main__":
    a = sys.argv[1:]
    main(Path(a[0]), Path(a[1]), int(a[2]) if len(a) > 2 else 2000, len(a) > 3 and a[3] == "one")
