"""``ember-tamp bench mpc``: one MPC step at the paper's settings and in the fast mode.

Both include encoding the observation. The naive figure scores the m0 sequences one at a time
(a Python loop, as a direct transcription of Eq. 5 would); the paper figure batches all
m0 × m1 Q evaluations into one call; the fast mode scores each predicted z_{t+L} with the
distilled value head V^k (m0 evaluations). The fast step is also timed at each search the
shipped skills' YAML ask for (``skills/<name>.yaml``'s m0 and L, as ``trainer.skill_config``
merges them), beside the paper's m0 = 150, L = 5 in the fast mode. VAE updates per second
(Eqs. 1-2, on batches of 64 frames) are timed for ours and for a naive 4-million-parameter conv
VAE.
"""

from __future__ import annotations

import time
from typing import Any

import torch

from ember_tamp import paths
from ember_tamp.bench import median_ms
from ember_tamp.learning.config import LearnerConfig, MPCConfig
from ember_tamp.learning.losses import vae_dynamics_loss
from ember_tamp.learning.models import ActionSpace, EmberModel
from ember_tamp.learning.mpc import select_action
from ember_tamp.learning.trainer import skill_config
from ember_tamp.skillspec import SkillSources, load_skills


@torch.no_grad()
def _naive_step(model: EmberModel, obs: torch.Tensor, stage: str, cfg: MPCConfig, space: ActionSpace) -> torch.Tensor:
    z = model.encode(obs)
    best, best_a = -float("inf"), None
    for _ in range(cfg.m0):
        seq = space.sample(cfg.L)
        z_L = model.f_T.rollout(z, space.normalize(seq)[None])[0, -1]
        a = space.normalize(space.sample(cfg.m1))
        score = float(model.Q(stage)(z_L.expand(cfg.m1, -1), a).max())
        if score > best:
            best, best_a = score, seq[0]
    assert best_a is not None
    return best_a


def _updates_per_s(model: EmberModel, frames: int, seconds: float = 6.0) -> float:
    """Updates of Eqs. 1-2 per second on ``frames`` observations (windows of two frames)."""
    opt = torch.optim.Adam(
        list(model.f_enc.parameters()) + list(model.f_dec.parameters()) + list(model.f_T.parameters())
    )
    n = len(model.cfg.cameras)
    obs = torch.randint(0, 255, (frames // 2, 2, n, 64, 64, 3), dtype=torch.uint8)
    actions = torch.zeros(frames // 2, 1, 5)
    steps, t0 = 0, time.perf_counter()
    while time.perf_counter() - t0 < seconds or steps < 2:
        loss = vae_dynamics_loss(model, obs, actions, 1.0)["total"]
        opt.zero_grad()
        loss.backward()
        opt.step()
        steps += 1
    return steps / (time.perf_counter() - t0)


def shipped_searches(cfg: LearnerConfig, sources: SkillSources = paths.SKILLS) -> list[tuple[int, int]]:
    """Each distinct (m0, L) that a skill's YAML asks for over ``cfg``, as ``trainer.skill_config`` merges them."""
    return sorted({(c.mpc.m0, c.mpc.L) for c in (skill_config(s, cfg) for s in load_skills(sources).values())})


def run(repeats: int = 10) -> dict[str, Any]:
    cfg = LearnerConfig()
    model = EmberModel(cfg).eval()
    stage = "bench/stage"
    model.add_stage(stage)
    space = ActionSpace()
    obs = torch.randint(0, 255, (1, len(cfg.cameras), 64, 64, 3), dtype=torch.uint8)
    paper, fast = cfg.mpc, cfg.mpc.model_copy(update={"fast": True})

    def step(mpc: MPCConfig) -> Any:
        return lambda: select_action(model, model.encode(obs), stage, mpc, space)

    paper_ms = median_ms(step(paper), repeats)
    fast_ms = median_ms(step(fast), repeats)
    shipped: dict[str, float] = {}
    for m0, L in shipped_searches(cfg):
        same = (m0, L) == (fast.m0, fast.L)  # the paper's m0 and L in the fast mode: the step just timed
        ms = fast_ms if same else median_ms(step(fast.model_copy(update={"m0": m0, "L": L})), repeats)
        shipped[f"fast_step_ms_m0_{m0}_L{L}"] = round(ms, 2)
    naive_ms = median_ms(lambda: _naive_step(model, obs, stage, paper, space), max(2, repeats // 4))
    ours = _updates_per_s(EmberModel(cfg), 64)
    big = EmberModel(cfg.model_copy(update={"channels": (48, 96, 192, 352)}))
    naive_vae = _updates_per_s(big, 64)
    count = sum(p.numel() for m in (model.f_enc, model.f_dec) for p in m.parameters())
    count_big = sum(p.numel() for m in (big.f_enc, big.f_dec) for p in m.parameters())
    return {
        "paper_step_ms": round(paper_ms, 1),
        "fast_step_ms": round(fast_ms, 2),
        **shipped,
        "naive_paper_step_ms": round(naive_ms, 1),
        "speedup_paper_vs_naive": round(naive_ms / paper_ms, 1),
        "q_evaluations_paper": paper.m0 * paper.m1,
        "vae_updates_per_s_batch64": round(ours, 2),
        "naive_vae_updates_per_s_batch64": round(naive_vae, 2),
        "vae_parameters": count,
        "naive_vae_parameters": count_big,
        "threads": torch.get_num_threads(),
    }
