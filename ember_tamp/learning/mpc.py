"""Action selection in the latent space: Eq. 5, and the comparison methods' variants of it.

Eq. 5: sample m0 sequences of L actions, roll f_T from z_t through each, score each by the
max over m1 uniformly sampled actions of f_Q^k at the predicted z_{t+L}, and execute the
first action of the best sequence.
"""

from __future__ import annotations

import torch

from ember_tamp.learning.config import MPCConfig
from ember_tamp.learning.models import ActionSpace, EmberModel, append_memory


@torch.no_grad()
def select_action(
    model: EmberModel,
    z: torch.Tensor,
    stage: str,
    cfg: MPCConfig,
    space: ActionSpace,
    method: str = "ember",
    generator: torch.Generator | None = None,
    previous_grip: float | None = None,
) -> torch.Tensor:
    """The action (5,) to execute from latent z (1, z_dim) while working on ``stage``.

    ``previous_grip`` is the gripper command last executed; with ``cfg.gripper_keep`` > 0 the
    sampled candidates tend to keep it (``ActionSpace.sample_sequences``); with
    ``cfg.gripper_steps == "one"`` each candidate holds one gripper command for its L steps; with
    ``cfg.motion_hold`` that share of the candidates holds its first motion for its L steps; with
    ``cfg.wrist == "fixed"`` no sampled action turns the wrist; with ``cfg.gripper_latch`` the hand
    lets go once (``ActionSpace.latch``: once ``previous_grip`` is open every command is, and within a
    candidate every command after its first open one).

    ``method``: ``ember`` (Eq. 5; with ``cfg.fast`` the distilled value head scores the
    sequences instead of the max over m1 of Q), ``ember-no-dynamics`` (argmax over m1 sampled
    actions of Q at z_t, no f_T), ``bee`` (the classifier's probability at the end of the f_T
    rollout is the score; no Q), ``ember-no-vae`` (Qt-Opt-like: argmax over m1 sampled actions of a
    CNN Q-function on the pixels). ``ember-skill-reward`` selects like ``ember``: it differs in its
    stages, not here.

    A stage with ensemble members (``EmberModel.members``) scores every candidate with each
    member's f_T and heads and takes the mean; where Q and V read the gripper memory
    (``EmberModel.with_memory``), z_t carries ``previous_grip`` and a candidate's z_{t+L} its own
    last command.
    """
    m0, m1, L = cfg.m0, cfg.m1, cfg.L
    fixed = cfg.wrist == "fixed"
    members = model.members(stage)  # the stage's own heads, then its ensemble members'
    if method in ("ember-no-dynamics", "ember-no-vae"):
        a = space.sample_sequences(
            m1, 1, cfg.gripper_keep, previous_grip, generator, fixed_wrist=fixed, latch=cfg.gripper_latch
        )[:, 0]
        if model.pixels:  # z is the image (1, C, H, W): one CNN pass, m1 actions scored against it
            q = model.Q(stage)(z, space.normalize(a)[None])[0]
        else:
            q = torch.stack(
                [model.Q(m)(model.with_memory(z, m, previous_grip).expand(m1, -1), space.normalize(a)) for m in members]
            ).mean(0)
        return a[int(q.argmax())]
    # 1. m0 candidate sequences of L actions, drawn once for every member.
    seqs = space.sample_sequences(
        m0, L, cfg.gripper_keep, previous_grip, generator, cfg.gripper_steps == "one", cfg.motion_hold, fixed,
        cfg.gripper_latch,
    )  # fmt: skip
    # 2-3. Each member rolls its f_T L steps from z_t through each and scores the predicted z_{t+L}
    # (the m1 actions of Eq. 5's maximum drawn once too); a candidate's score is their mean.
    actions = space.normalize(seqs)
    maximised: torch.Tensor | None = None
    if method != "bee" and not cfg.fast:
        maximised = space.normalize(space.sample(m0 * m1, generator, fixed)).view(m0, m1, 5)
        if cfg.gripper_latch:  # at z_{t+L} a candidate that has let go has only open commands
            maximised[..., 4] = torch.where(seqs[:, -1:, 4] < 0.5, -1.0, maximised[..., 4])
    score = torch.stack([_score(model, m, z, actions, maximised, method) for m in members]).mean(0)
    # 4. Execute the first action of the best sequence (its gripper command from Q at z_t, if asked).
    first = seqs[int(score.argmax()), 0]
    let_go = cfg.gripper_latch and previous_grip is not None and previous_grip < 0.5
    if cfg.gripper == "q" and method != "bee" and not let_go:
        both = first.repeat(2, 1)
        both[:, 4] = torch.tensor([0.0, 1.0])
        q = torch.stack(
            [model.Q(m)(model.with_memory(z, m, previous_grip).expand(2, -1), space.normalize(both)) for m in members]
        ).mean(0)
        first = both[int(q.argmax())]
    if cfg.gripper == "split" and not let_go:
        first = _split(first, seqs, score, previous_grip)
    return first


def _split(first: torch.Tensor, seqs: torch.Tensor, score: torch.Tensor, previous_grip: float | None) -> torch.Tensor:
    """``mpc.gripper: split``: the best sequence's first motion, with the release decided by the candidates.

    It opens now when the best candidate that lets go within its horizon outscores the best that
    holds throughout, and otherwise keeps the command last executed (the winner's own if unknown).
    """
    opens = (seqs[..., 4] < 0.5).any(dim=1)
    if not opens.any() or opens.all():
        return first
    first = first.clone()
    if float(score[opens].max()) > float(score[~opens].max()):
        first[4] = 0.0
    elif previous_grip is not None:
        first[4] = float(previous_grip)
    return first


def _score(
    model: EmberModel,
    stage: str,
    z: torch.Tensor,
    actions: torch.Tensor,
    a: torch.Tensor | None,
    method: str,
) -> torch.Tensor:
    """One set of heads' scores (m0,) of the normalised candidates ``actions`` (m0, L, 5) from z_t.

    ``a`` (m0, m1, 5) are Eq. 5's sampled actions for the maximum of Q (None for ``bee`` and the
    fast mode, which score by the classifier and the value head).
    """
    z_L = model.dynamics(stage).rollout(z.expand(actions.shape[0], -1), actions)[:, -1]
    if method == "bee":
        return torch.sigmoid(model.R(stage)(z_L))
    if model.reads_memory(stage):  # z_{t+L} carries the (normalised) command of the sequence's last step
        z_L = append_memory(z_L, actions[:, -1, 4])
    if a is None:
        return model.V(stage)(z_L)
    return model.Q(stage)(z_L.unsqueeze(1).expand(-1, a.shape[1], -1), a).amax(dim=1)
