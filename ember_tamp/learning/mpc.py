"""Action selection in the latent space: Eq. 5, and the comparison methods' variants of it.

Eq. 5: sample m0 sequences of L actions, roll f_T from z_t through each, score each by the
max over m1 uniformly sampled actions of f_Q^k at the predicted z_{t+L}, and execute the
first action of the best sequence.
"""

from __future__ import annotations

import torch

from ember_tamp.learning.config import MPCConfig
from ember_tamp.learning.models import ActionSpace, EmberModel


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
    ``cfg.wrist == "fixed"`` no sampled action turns the wrist.

    ``method``: ``ember`` (Eq. 5; with ``cfg.fast`` the distilled value head scores the
    sequences instead of the max over m1 of Q), ``ember-no-dynamics`` (argmax over m1 sampled
    actions of Q at z_t, no f_T), ``bee`` (the classifier's probability at the end of the f_T
    rollout is the score; no Q), ``ember-no-vae`` (Qt-Opt-like: argmax over m1 sampled actions of a
    CNN Q-function on the pixels). ``ember-skill-reward`` selects like ``ember``: it differs in its
    stages, not here.
    """
    m0, m1, L = cfg.m0, cfg.m1, cfg.L
    fixed = cfg.wrist == "fixed"
    if method in ("ember-no-dynamics", "ember-no-vae"):
        a = space.sample_sequences(m1, 1, cfg.gripper_keep, previous_grip, generator, fixed_wrist=fixed)[:, 0]
        if model.pixels:  # z is the image (1, C, H, W): one CNN pass, m1 actions scored against it
            q = model.Q(stage)(z, space.normalize(a)[None])[0]
        else:
            q = model.Q(stage)(z.expand(m1, -1), space.normalize(a))
        return a[int(q.argmax())]
    # 1. m0 candidate sequences of L actions.
    seqs = space.sample_sequences(
        m0, L, cfg.gripper_keep, previous_grip, generator, cfg.gripper_steps == "one", cfg.motion_hold, fixed
    )
    # 2. Roll the latent dynamics L steps from z_t through each.
    z_L = model.dynamics(stage).rollout(z.expand(m0, -1), space.normalize(seqs))[:, -1]
    # 3. Score each predicted z_{t+L}.
    if method == "bee":
        score = torch.sigmoid(model.R(stage)(z_L))
    elif cfg.fast:
        score = model.V(stage)(z_L)
    else:
        a = space.normalize(space.sample(m0 * m1, generator, fixed)).view(m0, m1, 5)
        score = model.Q(stage)(z_L.unsqueeze(1).expand(m0, m1, -1), a).amax(dim=1)
    # 4. Execute the first action of the best sequence (its gripper command from Q at z_t, if asked).
    first = seqs[int(score.argmax()), 0]
    if cfg.gripper == "q" and method != "bee":
        both = first.repeat(2, 1)
        both[:, 4] = torch.tensor([0.0, 1.0])
        first = both[int(model.Q(stage)(z.expand(2, -1), space.normalize(both)).argmax())]
    return first
