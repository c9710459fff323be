"""What Eq. 5 scores for letting go against holding over the cup (the fifty-second session).

At frames where the marker is held over the holder, draws Eq. 5's candidates as the skill's MPC
does (fast mode: V at f_T's z_{t+L}, with the candidate's last command as the memory) under the
latch, and splits them by their last command: the best score of a candidate that lets go against
the best of one that holds, and whether the best candidate, the one Eq. 5 executes the first
action of, lets go at its first step (with ``gripper_steps: one`` every candidate holds its first
command for its L steps: the skill file's setting, or ``one``).

- ``D``: the run's own training frames whose ``over-holder`` stage truly holds (by D's stored
  truth, for this report only) with the command last executed shut.
- ``home``: the frames of the exported skill run from TRIALS validation starts at home, as
  ``door_trace.py`` runs them, where the marker is in the hand and the hand within 1.5 cm of the
  holder's centre across (the simulator's truth, for this report only), split by the hand's height
  above the holder's base (14-22 cm, from where an opened hand inserts, "A fifty-first session").

Run from the repository root:
    python docs/results/fifty-second-session/release_scores.py D RUN SKILL_FILE [one]
    python docs/results/fifty-second-session/release_scores.py home WEIGHTS SKILL_FILE TRIALS [one]
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import torch

from ember_tamp.learning import checkpoint
from ember_tamp.learning.config import LearnerConfig
from ember_tamp.learning.dataset import EpisodeStore
from ember_tamp.learning.models import ActionSpace, EmberModel, append_memory
from ember_tamp.learning.trainer import skill_config, skill_stages
from ember_tamp.skillspec import SkillSpec, load_skill

SKILL = "insert-marker"


def split(
    model: EmberModel, stage: str, z: torch.Tensor, cfg: LearnerConfig, hold: bool, g: torch.Generator
) -> tuple[float, float, bool] | None:
    """(best letting-go score, best holding score, whether the best candidate opens at once) at z (1, d)."""
    space, m0, L = ActionSpace(), cfg.mpc.m0, cfg.mpc.L
    seqs = space.sample_sequences(
        m0, L, cfg.mpc.gripper_keep, 1.0, g, hold, fixed_wrist=cfg.mpc.wrist == "fixed", latch=True
    )
    a = space.normalize(seqs)
    with torch.no_grad():
        z_L = model.dynamics(stage).rollout(z.expand(m0, -1), a)[:, -1]
        score = model.V(stage)(append_memory(z_L, a[:, -1, 4])).ravel()
    let_go = seqs[:, -1, 4] < 0.5
    if not let_go.any() or let_go.all():
        return None
    return float(score[let_go].max()), float(score[~let_go].max()), bool(seqs[int(score.argmax()), 0, 4] < 0.5)


def report(label: str, rows: list[tuple[float, float, bool]]) -> None:
    if not rows:
        print(f"  {label}: 0 frames")
        return
    best_open, best_hold, first_open = (np.array(c) for c in zip(*rows, strict=True))
    print(
        f"  {label}: {len(rows)} frames; best letting-go candidate {np.median(best_open):.3f} median, best holding "
        f"one {np.median(best_hold):.3f}; a letting-go candidate best on {np.mean(best_open > best_hold):.3f}; "
        f"the best candidate lets go at its first step (the command executed) on {np.mean(first_open):.3f}"
    )


def setup(model: EmberModel, skill_file: Path, one: bool) -> tuple[SkillSpec, LearnerConfig, str, bool]:
    spec = load_skill(skill_file)
    cfg = skill_config(spec, model.cfg)
    stage = skill_stages(spec, cfg)[-1]  # the stage the skill works on over the holder
    return spec, cfg, stage, one or cfg.mpc.gripper_steps == "one"


def on_d(run: Path, skill_file: Path, one: bool) -> None:
    torch.set_num_threads(1)
    model, meta = checkpoint.load(run / "model.safetensors")
    _, cfg, stage, hold = setup(model, skill_file, one)
    D = EpisodeStore(run / "data", readonly=True)
    random_ones = meta.get("config", {}).get("pretrain_trajectories", 0)
    own = [e.index for e in D.entries if e.skill == SKILL][random_ones:]
    g, rows = torch.Generator().manual_seed(0), []
    for i in own:
        rec = D.record(i)
        acts = np.load(run / "data" / f"{i:06d}" / "steps.npz")["actions"]
        memory = np.concatenate([[rec["info"].get("grip", 1.0)], acts[:, 4]])
        over = [t for t, s in enumerate(rec["info"]["stages"]) if "over-holder" in s and memory[t] > 0.5]
        if over:
            z = model.encode(np.array(D.obs(i))[over], SKILL)
            rows += [r for k in range(len(over)) if (r := split(model, stage, z[k : k + 1], cfg, hold, g)) is not None]
    how = "one command held over each" if hold else "commands drawn step by step"
    print(f"{run}: D's frames held over the holder, {cfg.mpc.m0} candidates of {cfg.mpc.L} steps, {how} ({stage})")
    report("all", rows)


def from_home(weights: Path, skill_file: Path, trials: int, one: bool) -> None:
    from ember_tamp.evaluation import run_learned, trial_seed
    from sim import samplers
    from sim.scene import DeskScene

    torch.set_num_threads(1)
    model = checkpoint.load(weights)[0]
    spec, cfg, stage, hold = setup(model, skill_file, one)
    g = torch.Generator().manual_seed(0)
    rows: dict[str, list[tuple[float, float, bool]]] = {"14-22 cm up": [], "elsewhere": []}
    index = samplers.SKILL_ROWS.index(SKILL)
    with DeskScene(cameras=tuple(model.cfg.cameras)) as scene:
        for i in range(trials):
            seed = trial_seed(0, index, i, "val")
            samplers.sample_skill(scene, SKILL, np.random.default_rng(seed), "val")

            def record(_t: int, _policy: object) -> None:
                to_holder = scene.ee_pose()[0] - scene.pose(scene.holder)[0]
                carried = scene.grasp is not None and scene.grasp.item is not None
                if carried and float(np.linalg.norm(to_holder[:2])) < 0.015:
                    z = model.encode(scene.render()[None], SKILL)
                    r = split(model, stage, z, cfg, hold, g)
                    if r is not None:
                        rows["14-22 cm up" if 0.14 <= to_holder[2] <= 0.22 else "elsewhere"].append(r)

            run_learned(scene, model, spec, "ember", model.cfg.H_test, seed, None, False, record)
    how = "one command held over each" if hold else "commands drawn step by step"
    print(f"{weights}: {trials} validation starts from home, the marker held within 1.5 cm of the holder, {how}")
    for label, r in rows.items():
        report(label, r)


if __name__ == "__main__":
    a = sys.argv[1:]
    if a[0] == "D":
        on_d(Path(a[1]), Path(a[2]), "one" in a[3:])
    else:
        from_home(Path(a[1]), Path(a[2]), int(a[3]), "one" in a[4:])
