"""One function per equation of the paper.

Eq. 1 (the VAE's evidence lower bound) and Eq. 2 (the L-step latent dynamics) are minimised
jointly; Eq. 3 trains each stage's classifier; Eq. 4 each stage's Q-function.

Eq. 4 as printed multiplies gamma by the reward, r + gamma·r·max Q, which would give no value
to states short of success. We read it as termination at success: y = r + gamma·(1 − r)·max Q,
the usual form for success-classifier rewards (docs/learning.md).
"""

from __future__ import annotations

import torch
from torch.nn import functional as F

from ember_tamp.learning.models import ActionSpace, Dynamics, EmberModel, open_where_let_go, to_input

MOVING = 0.1  # summed colour difference from the batch's per-pixel median that counts as moving


def vae_loss(model: EmberModel, x: torch.Tensor, foreground: float = 0.0) -> dict[str, torch.Tensor]:
    """Eq. 1's two terms on float images x (N, 3·n_cameras, H, W): squared error and KL, batch means.

    ``foreground`` > 0 weighs a pixel's squared error by 1 + foreground where it differs from the
    batch's per-pixel median by more than ``MOVING`` (ours, docs/learning.md): over frames of
    many episodes the median is the scene's static part, so the weight falls on what moves (the
    arm, the drawers, the door, the items, which cover a few pixels of each camera).
    """
    mu, logvar = model.f_enc(x)
    z = mu + torch.randn_like(mu) * (0.5 * logvar).exp()
    err = F.mse_loss(model.f_dec(z), x, reduction="none")
    if foreground > 0:
        n, c, h, w = x.shape
        moving = (x - x.median(dim=0, keepdim=True).values).abs().view(n, c // 3, 3, h, w).sum(2) > MOVING
        err = err * (1 + foreground * moving.float().repeat_interleave(3, dim=1))
    rec = err.sum(dim=(1, 2, 3)).mean()
    kl = (-0.5 * (1 + logvar - mu.pow(2) - logvar.exp()).sum(dim=1)).mean()
    return {"recon": rec, "kl": kl, "mu": mu}


def vae_dynamics_loss(
    model: EmberModel, obs: torch.Tensor, actions: torch.Tensor, beta: float, foreground: float = 0.0
) -> dict[str, torch.Tensor]:
    """Eqs. 1-2 on a batch of L-step windows.

    Args:
        model: the shared model (f_enc, f_dec, f_T).
        obs: uint8 (B, L + 1, n_cameras, H, W, 3).
        actions: normalised (B, L, 5).
        beta: the weight of the KL term.
        foreground: the weight of moving pixels' error (``vae_loss``; 0: the paper's Eq. 1).

    """
    b, l1 = obs.shape[:2]
    x = to_input(obs.reshape(b * l1, *obs.shape[2:]))
    vae = vae_loss(model, x, foreground)
    rec, kl = vae["recon"], vae["kl"]
    mu = model.with_cue(vae["mu"], x).view(b, l1, -1)  # the latent f_T rolls (z, and the cue when there is one)
    dyn = dynamics_loss(model.f_T, mu, actions)
    return {
        "vae": rec + beta * kl,
        "recon": rec,
        "kl": kl,
        "dynamics": dyn,
        "total": rec + beta * kl + dyn,
        "mu": mu.detach(),
    }


def dynamics_loss(f_T: Dynamics, z: torch.Tensor, actions: torch.Tensor) -> torch.Tensor:
    """Eq. 2 on latent windows z (B, L + 1, d): f_T(z_t, a_{t:t+l-1}), l = 1..L, against z_{t+l} (detached)."""
    return (f_T.rollout(z[:, 0], actions) - z[:, 1:].detach()).pow(2).sum(dim=-1).mean()


def classifier_loss(
    model: EmberModel,
    stage: str,
    z_pos: torch.Tensor,
    z_neg: torch.Tensor,
    prior: float = 0.0,
    mixup: float = 0.0,
    generator: torch.Generator | None = None,
) -> torch.Tensor:
    """Eq. 3 for stage ``stage``'s head; see :func:`classifier_head_loss`.

    The classifier reads z alone: a gripper memory the latents carry (``grip_memory``) is cut off.
    """
    z_pos, z_neg = model.classifier_input(z_pos, stage), model.classifier_input(z_neg, stage)
    return classifier_head_loss(model.R(stage), z_pos, z_neg, prior, mixup, generator)


def classifier_head_loss(
    head: torch.nn.Module,
    z_pos: torch.Tensor,
    z_neg: torch.Tensor,
    prior: float = 0.0,
    mixup: float = 0.0,
    generator: torch.Generator | None = None,
) -> torch.Tensor:
    """Eq. 3: example images (positives) against robot-collected images (negatives).

    The two sides are weighted equally, however many of each the minibatch holds, so that the
    classifier's 0.5 means "as likely an example as the robot's own frame" (ours: the paper does
    not say how it balances them).

    With ``prior`` > 0 (ours, not the paper's), D's frames are read as *unlabelled* rather than
    negative: a mixture holding a share ``prior`` of frames where the stage holds (a drawer is
    open in about a fifth of what the robot sees, shut in the rest). The negatives' term is then
    the non-negative positive-unlabelled estimate (nnPU; Kiryo et al., NeurIPS 2017) of the loss
    on true negatives, (E_u[l(f, 0)] − prior·E+[l(f, 0)]) / (1 − prior), still weighted equally
    with the positives'; when that estimate falls below zero its negative is minimised instead,
    as that paper does. At ``prior`` = 0 this is exactly the balanced Eq. 3 above.

    With ``mixup`` = alpha > 0 (ours, after the classifier of VICE's reference implementation,
    softlearning, which mixes its classifier's inputs; Zhang et al., ICLR 2018), each input is
    first blended with one of the other side's, drawn at random: lam ~ Beta(alpha, alpha), kept
    at max(lam, 1 − lam) so that it stays nearer its own side, z = lam·z + (1 − lam)·z_other,
    and its target is lam for a positive, 1 − lam for a negative, so that the head rises
    gradually between the two sides rather than around each of its 100 examples. Measured
    offline on close-left-drawer it did not stop the head rejecting the robot's own shut frames
    it trains against (docs/journal.md, "A thirty-fourth session"). The plain Eq. 3 only (not
    with ``prior``).
    """
    if mixup > 0:
        if prior:
            raise ValueError("classifier mixup is not defined with a positive-unlabelled prior")
        return _mixup_loss(head, z_pos, z_neg, mixup, generator)
    out_pos, out_neg = head(z_pos), head(z_neg)
    pos = F.binary_cross_entropy_with_logits(out_pos, torch.ones(len(z_pos)))
    neg = F.binary_cross_entropy_with_logits(out_neg, torch.zeros(len(z_neg)))
    if not prior:
        return 0.5 * (pos + neg)
    pos_as_neg = F.binary_cross_entropy_with_logits(out_pos, torch.zeros(len(z_pos)))
    negative_risk = (neg - prior * pos_as_neg) / (1 - prior)
    if negative_risk < 0:
        return -0.5 * negative_risk
    return 0.5 * (pos + negative_risk)


def _mixup_loss(
    head: torch.nn.Module, z_pos: torch.Tensor, z_neg: torch.Tensor, alpha: float, generator: torch.Generator | None
) -> torch.Tensor:
    """Eq. 3 with each side's inputs blended towards the other side's (``classifier_head_loss``)."""

    def blend(z: torch.Tensor, other: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        pick = torch.randint(len(other), (len(z),), generator=generator)
        lam = torch.distributions.Beta(alpha, alpha).sample((len(z),))  # torch's own stream
        lam = torch.maximum(lam, 1 - lam).view(-1, *([1] * (z.dim() - 1)))
        return lam * z + (1 - lam) * other[pick], lam.view(-1)

    x_pos, lam_pos = blend(z_pos, z_neg)
    x_neg, lam_neg = blend(z_neg, z_pos)
    pos = F.binary_cross_entropy_with_logits(head(x_pos), lam_pos)
    neg = F.binary_cross_entropy_with_logits(head(x_neg), 1 - lam_neg)
    return 0.5 * (pos + neg)


@torch.no_grad()
def q_target(
    model: EmberModel,
    stage: str,
    z_next: torch.Tensor,
    space: ActionSpace,
    m1: int,
    gamma: float,
    generator: torch.Generator | None = None,
    r: torch.Tensor | None = None,
    n_step: int = 1,
    window: int = 1,
    latch: bool = False,
    done: torch.Tensor | None = None,
) -> torch.Tensor:
    """Y = r + gamma·(1 − r)·max over m1 uniform actions of the target Q, r = 1{f_R(z') > 0.5} unless given.

    z_next holds the next frames of windows of ``window`` transitions each (flattened), and each
    target backs the rewards of up to ``n_step`` of its window's later frames up at once
    (``n_step_returns``; n_step 1, the default, is the one-step target above). With ``latch``
    (``mpc.gripper_latch``; z_next carries the gripper memory) the maximum at a latent whose
    memory is open is over open commands only. ``done`` (as z_next, 1 where z_next ends its
    episode for good: ``mpc.release_steps``) stops the bootstrap there: y = r.
    """
    if r is None:
        r = (model.success_prob(z_next, stage) > 0.5).float()
    b = len(z_next)
    a = space.normalize(space.sample(b * m1, generator)).view(b, m1, 5)
    if latch:
        open_where_let_go(a, z_next)
    q = _over_actions(model, model.Q(stage, target=True), z_next, a).amax(dim=1)
    if done is not None:
        q = q * (1 - done)
    return n_step_returns(r.view(-1, window), q.view(-1, window), gamma, n_step).reshape(-1)


def n_step_returns(r: torch.Tensor, q: torch.Tensor, gamma: float, n: int) -> torch.Tensor:
    """Eq. 4's targets for windows of L transitions, each backed up over h = min(n, L − j) steps.

    r[:, j] is the reward at frame j + 1 of a window, q[:, j] the bootstrap max_a Q'(z_{j+1}, a);
    y_j = r_j + gamma·(1 − r_j)·y_{j+1} over h steps, ending on q (termination at success, as
    the one-step target; the window's own later actions stand in for the maximum between).
    n = 1 is the one-step target.
    """
    L = r.shape[1]
    g = r + gamma * (1 - r) * q  # one step from every j
    y = g.clone()
    for h in range(2, min(n, L) + 1):
        g = r[:, : L - h + 1] + gamma * (1 - r[:, : L - h + 1]) * g[:, 1:]  # h steps from j = 0 .. L - h
        y[:, : L - h + 1] = g
    return y


def _over_actions(model: EmberModel, head: torch.nn.Module, z: torch.Tensor, a: torch.Tensor) -> torch.Tensor:
    """Q(z_i, a_ij) for b latents (or images) and (b, m, 5) actions."""
    if model.pixels:
        return head(z, a)  # the CNN runs once per image
    return head(z.unsqueeze(1).expand(*a.shape[:2], -1), a)


def q_loss(model: EmberModel, stage: str, z: torch.Tensor, a: torch.Tensor, y: torch.Tensor) -> torch.Tensor:
    """Eq. 4: squared error between f_Q^k(z_t, a_t) and its target."""
    return F.mse_loss(model.Q(stage)(z, a), y)


@torch.no_grad()
def value_target(
    model: EmberModel,
    stage: str,
    z: torch.Tensor,
    space: ActionSpace,
    m1: int,
    generator: torch.Generator | None = None,
    latch: bool = False,
) -> torch.Tensor:
    """Max over m1 uniform actions of f_Q^k(z, a): what the fast mode's value head learns.

    ``latch`` as in ``q_target``.
    """
    b = len(z)
    a = space.normalize(space.sample(b * m1, generator)).view(b, m1, 5)
    if latch:
        open_where_let_go(a, z)
    return _over_actions(model, model.Q(stage), z, a).amax(dim=1)
