"""The networks of EMBER, named after the paper's symbols.

- ``f_enc``, ``f_dec``: the VAE over the multi-camera observation (Eq. 1). The cameras are
  stacked as channels of one 64×64 image. The paper uses a greedy hierarchical VAE with the
  current frame as context; ours is a plain convolutional VAE (docs/learning.md says why).
- ``f_T``: the latent dynamics, z_{t+1} = z_t + MLP(z_t, a_t), rolled out L steps (Eq. 2).
- ``f_R[k]``: one success classifier per stage k (Eq. 3), on the latent.
- ``f_Q[k]``, ``f_Q_target[k]``: one Q-function per stage (Eq. 4) and its target network.
- ``f_V[k]``: a value head distilled from max_a f_Q[k] (the fast MPC mode; not in the paper).

Stage keys are ``"<skill>/<stage>"``, as in ``skills/<skill>.yaml``.
"""

from __future__ import annotations

import copy
from collections.abc import Iterable

import numpy as np
import torch
from torch import nn

from ember_tamp.errors import BadInput, Problem
from ember_tamp.learning.config import LearnerConfig


class ActionSpace:
    """The paper's 5-D action: translation (cm), wrist rotation (rad), gripper {0, 1}.

    Networks see actions scaled to [-1, 1] (the gripper as -1 open, +1 closed).
    """

    def __init__(self, max_translation_cm: float = 4.0, max_rotation: float = 0.3) -> None:
        self.scale = torch.tensor([max_translation_cm] * 3 + [max_rotation])

    def sample(self, n: int, generator: torch.Generator | None = None, fixed_wrist: bool = False) -> torch.Tensor:
        """``n`` actions drawn uniformly from the box (the gripper uniformly from {0, 1}).

        With ``fixed_wrist`` every wrist rotation is 0 (the hand keeps its yaw), the draws unchanged.
        """
        cont = (torch.rand(n, 4, generator=generator) * 2 - 1) * self.scale
        if fixed_wrist:
            cont[:, 3] = 0.0
        grip = torch.randint(0, 2, (n, 1), generator=generator).float()
        return torch.cat([cont, grip], dim=1)

    def sample_sequences(
        self,
        n: int,
        length: int,
        keep: float,
        previous: float | None,
        generator: torch.Generator | None = None,
        hold: bool = False,
        motion_hold: float = 0.0,
        fixed_wrist: bool = False,
        latch: bool = False,
    ) -> torch.Tensor:
        """``n`` sequences (n, length, 5) of ``sample``'s actions whose gripper commands persist.

        Each step's gripper command is the step before's (``previous`` for the first, when given)
        with probability ``keep``, else drawn uniformly; ``keep = 0`` is ``sample`` itself. With
        ``hold`` every step then takes its sequence's first command (the motions as before).
        With ``motion_hold`` the first round(n · motion_hold) sequences repeat their first motion
        (translation and wrist rotation) over all their steps, straight lines; the draws are the
        same whatever it is, so 0 is the uniform sampling draw for draw. ``fixed_wrist`` as for
        ``sample``. With ``latch`` each sequence lets go once (``ActionSpace.latch``, from
        ``previous``), after the rest.
        """
        seqs = self.sample(n * length, generator, fixed_wrist).view(n, length, 5)
        held = round(n * motion_hold)
        if held:
            seqs[:held, 1:, :4] = seqs[:held, :1, :4]
        if keep > 0.0:
            kept = torch.rand(n, length, generator=generator) < keep
            for t in range(length):
                before = seqs[:, t - 1, 4] if t else (None if previous is None else torch.full((n,), float(previous)))
                if before is not None:
                    seqs[:, t, 4] = torch.where(kept[:, t], before, seqs[:, t, 4])
        if hold:
            seqs[:, 1:, 4] = seqs[:, :1, 4]
        return self.latch(seqs, previous) if latch else seqs

    @staticmethod
    def latch(seqs: torch.Tensor, previous: float | None) -> torch.Tensor:
        """``seqs`` (n, length, 5), in place, with each sequence's gripper let go once (``mpc.gripper_latch``).

        From a sequence's first open command on, every command is open; with ``previous`` open
        (the command last executed) every command is.
        """
        if previous is not None and previous < 0.5:
            seqs[..., 4] = 0.0
        else:
            seqs[..., 4] = torch.cummin(seqs[..., 4], dim=-1).values
        return seqs

    def normalize(self, a: torch.Tensor) -> torch.Tensor:
        return torch.cat([a[..., :4] / self.scale, grip_signal(a[..., 4:])], dim=-1)


def mlp(inp: int, hidden: int, out: int, layers: int) -> nn.Sequential:
    """``layers`` linear layers with ELU between them."""
    dims = [inp] + [hidden] * (layers - 1) + [out]
    mods: list[nn.Module] = []
    for i in range(layers):
        mods.append(nn.Linear(dims[i], dims[i + 1]))
        if i < layers - 1:
            mods.append(nn.ELU())
    return nn.Sequential(*mods)


def to_input(obs: torch.Tensor | np.ndarray) -> torch.Tensor:
    """uint8 (B, n_cameras, H, W, 3) to float (B, 3·n_cameras, H, W) in [0, 1]."""
    x = torch.as_tensor(obs)
    b, n, h, w, c = x.shape
    return x.permute(0, 1, 4, 2, 3).reshape(b, n * c, h, w).float().div_(255.0)


def windows_to_input(obs: torch.Tensor | np.ndarray) -> torch.Tensor:
    """uint8 windows (B, T, n_cameras, H, W, 3) to float (B, T, 3·n_cameras, H, W): pixel heads' input."""
    x = torch.as_tensor(obs)
    return to_input(x.reshape(-1, *x.shape[2:])).view(*x.shape[:2], -1, *x.shape[-3:-1])


class Encoder(nn.Module):
    """f_enc: q(z | s), a diagonal Gaussian.

    ``views`` = 1 reads the cameras stacked as the channels of one image; ``views`` = n runs
    one convolutional trunk over each camera's image alone and concatenates their features
    (``encoder: per-camera``), so that a small thing in one view is not mixed at the first
    layer with what the other cameras show at the same pixels.
    """

    def __init__(self, in_channels: int, channels: Iterable[int], z_dim: int, image_size: int, views: int = 1) -> None:
        super().__init__()
        self.views = views
        layers: list[nn.Module] = []
        c = in_channels // views
        size = image_size
        for out in channels:
            layers += [nn.Conv2d(c, out, 4, stride=2, padding=1), nn.ELU()]
            c, size = out, size // 2
        self.conv = nn.Sequential(*layers, nn.Flatten())
        self.head = nn.Linear(views * c * size * size, 2 * z_dim)

    def forward(self, x: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        b, ch, h, w = x.shape
        features = self.conv(x.reshape(b * self.views, ch // self.views, h, w)).reshape(b, -1)
        mu, logvar = self.head(features).chunk(2, dim=-1)
        return mu, logvar.clamp(-10, 5)


class Decoder(nn.Module):
    """f_dec: p(s | z), pixel means in [0, 1]."""

    def __init__(self, out_channels: int, channels: Iterable[int], z_dim: int, image_size: int) -> None:
        super().__init__()
        chans = list(channels)[::-1]
        self.size = image_size // 2 ** len(chans)
        self.first = chans[0]
        self.head = nn.Linear(z_dim, chans[0] * self.size * self.size)
        layers: list[nn.Module] = []
        for i, c in enumerate(chans):
            out = chans[i + 1] if i + 1 < len(chans) else out_channels
            layers.append(nn.ConvTranspose2d(c, out, 4, stride=2, padding=1))
            if i + 1 < len(chans):
                layers.append(nn.ELU())
        self.deconv = nn.Sequential(*layers)

    def forward(self, z: torch.Tensor) -> torch.Tensor:
        h = self.head(z).view(-1, self.first, self.size, self.size)
        return torch.sigmoid(self.deconv(nn.functional.elu(h)))


class Dynamics(nn.Module):
    """f_T: the latent dynamics model, trained on L-step rollouts (Eq. 2)."""

    def __init__(self, z_dim: int, hidden: int) -> None:
        super().__init__()
        self.net = mlp(z_dim + 5, hidden, z_dim, 3)

    def forward(self, z: torch.Tensor, a: torch.Tensor) -> torch.Tensor:
        return z + self.net(torch.cat([z, a], dim=-1))

    def rollout(self, z: torch.Tensor, actions: torch.Tensor) -> torch.Tensor:
        """Z (B, z_dim), normalised actions (B, L, 5) to the predicted (B, L, z_dim)."""
        out = []
        for t in range(actions.shape[1]):
            z = self(z, actions[:, t])
            out.append(z)
        return torch.stack(out, dim=1)


class LatentHead(nn.Module):
    """A five-layer network on the latent (f_R) or on the latent and an action (f_Q, f_V)."""

    def __init__(self, z_dim: int, hidden: int, layers: int, with_action: bool) -> None:
        super().__init__()
        self.with_action = with_action
        self.net = mlp(z_dim + (5 if with_action else 0), hidden, 1, layers)

    def forward(self, z: torch.Tensor, a: torch.Tensor | None = None) -> torch.Tensor:
        x = torch.cat([z, a], dim=-1) if self.with_action and a is not None else z
        return self.net(x).squeeze(-1)


class PixelHead(nn.Module):
    """A CNN on the pixels, optionally with an action: the heads of ``ember-no-vae`` (Qt-Opt-like)."""

    def __init__(
        self, in_channels: int, channels: Iterable[int], image_size: int, hidden: int, with_action: bool
    ) -> None:
        super().__init__()
        self.with_action = with_action
        layers: list[nn.Module] = []
        c, size = in_channels, image_size
        for out in channels:
            layers += [nn.Conv2d(c, out, 4, stride=2, padding=1), nn.ELU()]
            c, size = out, size // 2
        self.trunk = nn.Sequential(*layers, nn.Flatten(), nn.Linear(c * size * size, hidden), nn.ELU())
        self.net = mlp(hidden + (5 if with_action else 0), hidden, 1, 3)

    def forward(self, x: torch.Tensor, a: torch.Tensor | None = None) -> torch.Tensor:
        feature = self.trunk(x)
        if self.with_action and a is not None:
            # One trunk pass per image, shared by all the actions scored against it.
            feature = feature.view(*feature.shape[:1], *([1] * (a.dim() - 2)), -1).expand(*a.shape[:-1], -1)
            return self.net(torch.cat([feature, a], dim=-1)).squeeze(-1)
        return self.net(feature).squeeze(-1)


class ColourCue(nn.Module):
    """Where each camera's rarely seen colours are: features appended to z (``cue: rare-colour``; ours).

    Eq. 1's latent does not keep where a 5-15 pixel item is (docs/journal.md, "A seventeenth
    session"), though the pixels do. This reads it back with no learning and no label. Fitted
    once on frames of the robot's own data (``fit``), it holds each camera's mean image and the
    share of each of 512 colour bins among the pixels that differ from it (by 0.1 in a channel:
    the moving pixels, mostly the arm's). A frame's moving pixels are then weighted by their
    colour's rarity (1/sqrt of its share, over its mean on the fitting frames, clipped at 30),
    so that an item's colours outweigh the arm's, and each camera contributes the weighted
    centroid (x, y in [-1, 1]) and log mass of the weights raised to the powers 1, 2 and 4:
    ``dim`` = 9 per camera, standardised over the fitting frames.
    """

    POWERS = (1, 2, 4)
    BINS = 8  # per colour channel
    MOVING = 0.1
    CLIP = 30.0
    background: torch.Tensor
    share: torch.Tensor
    norm: torch.Tensor
    mean: torch.Tensor
    std: torch.Tensor
    fitted: torch.Tensor
    grid: torch.Tensor

    def __init__(self, cameras: int, image_size: int) -> None:
        super().__init__()
        self.dim = 3 * len(self.POWERS) * cameras
        self.register_buffer("background", torch.zeros(cameras, 3, image_size, image_size))
        self.register_buffer("share", torch.zeros(self.BINS**3))
        self.register_buffer("norm", torch.ones(()))  # the mean rarity of the fitting frames' moving pixels
        self.register_buffer("mean", torch.zeros(self.dim))
        self.register_buffer("std", torch.ones(self.dim))
        self.register_buffer("fitted", torch.zeros(()))
        self.register_buffer("grid", torch.linspace(-1, 1, image_size))

    @property
    def is_fitted(self) -> bool:
        return bool(self.fitted)

    def _codes(self, x: torch.Tensor) -> torch.Tensor:
        q = (x * (self.BINS - 1e-3)).long()
        return (q[:, :, 0] * self.BINS + q[:, :, 1]) * self.BINS + q[:, :, 2]  # (B, C, H, W)

    def _moving(self, x: torch.Tensor) -> torch.Tensor:
        return (x - self.background).abs().amax(2) > self.MOVING

    def _raw(self, x: torch.Tensor) -> torch.Tensor:
        """(B, C, 3, H, W) floats to the unstandardised features (B, dim)."""
        moving = self._moving(x)
        rare = ((self.share[self._codes(x)] + 1e-4).rsqrt() * moving / self.norm).clamp(max=self.CLIP)
        out = []
        for p in self.POWERS:
            m = rare**p
            mass = m.sum((2, 3)) + 1e-6
            out += [(m * self.grid).sum((2, 3)) / mass, (m * self.grid[:, None]).sum((2, 3)) / mass, mass.log()]
        return torch.cat(out, dim=1)

    @torch.no_grad()
    def fit(self, obs: torch.Tensor | np.ndarray) -> None:
        """The background, colour shares and feature scaling from uint8 frames (N, n_cameras, H, W, 3)."""
        x = self._split(to_input(obs))
        self.background.copy_(x.mean(0))
        moving = self._moving(x)
        counts = torch.bincount(self._codes(x)[moving], minlength=self.BINS**3).float()
        self.share.copy_(counts / counts.sum().clamp(min=1))
        if moving.any():
            self.norm.copy_((self.share[self._codes(x)[moving]] + 1e-4).rsqrt().mean())
        raw = torch.cat([self._raw(x[i : i + 256]) for i in range(0, len(x), 256)])
        self.mean.copy_(raw.mean(0))
        self.std.copy_(raw.std(0).clamp(min=1e-3) if len(raw) > 1 else torch.ones(self.dim))
        self.fitted.fill_(1.0)

    def _split(self, x: torch.Tensor) -> torch.Tensor:
        b, c, h, w = x.shape
        return x.view(b, c // 3, 3, h, w)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """Float images (B, 3·n_cameras, H, W) to the standardised features (B, dim)."""
        return (self._raw(self._split(x)) - self.mean) / self.std


#: The ModuleDicts that hold one head per stage.
HEAD_PARTS = ("f_R", "f_Q", "f_Q_target", "f_V")


def skill_of(stage: str) -> str:
    """The skill of a stage key ``"<skill>/<stage>"``."""
    return stage.split("/")[0]


#: Marks an ensemble member's heads: ``"<skill>~<i>/<stage>"`` acts with ``"<skill>/<stage>"``.
MEMBER = "~"


def member_stage(stage: str, i: int) -> str:
    """The key of member ``i``'s heads for ``stage`` (``"<skill>/<stage>"``)."""
    skill, _, name = stage.partition("/")
    return f"{skill}{MEMBER}{i}/{name}"


def is_member(stage: str) -> bool:
    """Whether a stage key (or skill name) is an ensemble member's, not a skill's own."""
    return MEMBER in skill_of(stage)


def grip_signal(grip: torch.Tensor | float) -> torch.Tensor:
    """A gripper command (0 open, 1 shut) as the networks read it: -1 open, +1 shut."""
    return torch.as_tensor(grip) * 2 - 1


def open_where_let_go(a: torch.Tensor, z: torch.Tensor) -> torch.Tensor:
    """Normalised actions a (b, m, 5), in place, open wherever latent z (b, d + 1)'s gripper memory is open.

    Under ``mpc.gripper_latch`` a hand that has let go never closes again, so Q's maximum at such a
    latent is over open commands only (it has never seen another there).
    """
    a[..., 4] = torch.where(z[:, -1:] < 0, torch.full_like(a[..., 4], -1.0), a[..., 4])
    return a


def append_memory(z: torch.Tensor, memory: torch.Tensor | float) -> torch.Tensor:
    """A latent z (..., d) with the gripper memory appended: normalised commands (-1 open, +1 shut; 0 unknown)."""
    g = torch.as_tensor(memory, dtype=z.dtype).expand(z.shape[:-1])
    return torch.cat([z, g.unsqueeze(-1)], dim=-1)


def _key(stage: str) -> str:
    return stage.replace("/", "__")  # ModuleDict keys may not contain dots; slashes are fine but explicit


class EmberModel(nn.Module):
    """All of f: one VAE and one dynamics model shared by every skill, heads per stage."""

    def __init__(self, cfg: LearnerConfig) -> None:
        super().__init__()
        channels = 3 * len(cfg.cameras)
        self.cfg = cfg
        views = len(cfg.cameras) if cfg.encoder == "per-camera" else 1
        self.f_enc = Encoder(channels, cfg.channels, cfg.z_dim, cfg.image_size, views)
        self.f_dec = Decoder(channels, cfg.channels, cfg.z_dim, cfg.image_size)
        #: ``cue: rare-colour``: features appended to z wherever f_T and the heads read the latent.
        self.cue = ColourCue(len(cfg.cameras), cfg.image_size) if cfg.cue == "rare-colour" else None
        self.latent_dim = cfg.z_dim + (self.cue.dim if self.cue is not None else 0)
        self.f_T = Dynamics(self.latent_dim, cfg.hidden)
        #: Per skill, the f_T a grafted skill trained beside (``checkpoint.graft``); a skill not
        #: here plans with the shared f_T. Training never fills it.
        self.f_T_own = nn.ModuleDict()
        #: Per skill, the colour cue a grafted skill was trained with (``checkpoint.graft``) on a
        #: model without one: that skill's heads and own f_T read f_enc's mean with this cue
        #: appended (``encode(obs, skill)``); every other skill reads the model's latent.
        self.cue_own = nn.ModuleDict()
        #: ``ember-no-vae``: the heads work on pixels through CNNs; there is no latent and no f_T.
        self.pixels = cfg.method == "ember-no-vae"
        #: Skills whose Q-functions and value heads read z with the gripper command last executed
        #: appended (``with_memory``): every skill of a run trained with ``grip_memory``, and a
        #: grafted skill that was (``checkpoint.graft``). f_T and the classifiers read z alone.
        self.memory: set[str] = set()
        self.f_R = nn.ModuleDict()
        self.f_Q = nn.ModuleDict()
        self.f_Q_target = nn.ModuleDict()
        self.f_V = nn.ModuleDict()

    # -- heads ----------------------------------------------------------------------------------

    @property
    def stages(self) -> list[str]:
        return [k.replace("__", "/") for k in self.f_R]

    def add_stage(self, stage: str) -> None:
        """Give a stage its classifier, Q-function (with target) and value head."""
        k = _key(stage)
        if k in self.f_R:
            return
        c, width = self.cfg, self.latent_dim_of(skill_of(stage))
        acting = width + (1 if self.reads_memory(stage) else 0)  # what Q and V read
        if self.pixels:
            n = 3 * len(c.cameras)
            self.f_R[k] = PixelHead(n, c.channels, c.image_size, c.hidden, with_action=False)
            self.f_Q[k] = PixelHead(n, c.channels, c.image_size, c.hidden, with_action=True)
        else:
            self.f_R[k] = LatentHead(width, c.hidden, c.head_layers, with_action=False)
            self.f_Q[k] = LatentHead(acting, c.hidden, c.head_layers, with_action=True)
        self.f_Q_target[k] = copy.deepcopy(self.f_Q[k]).requires_grad_(False)
        self.f_V[k] = LatentHead(acting, c.hidden, 3, with_action=False)

    def reads_memory(self, stage: str) -> bool:
        """Whether a stage's (or skill's) Q-function and value head read the gripper memory."""
        return self.cfg.grip_memory or skill_of(stage) in self.memory

    def with_memory(self, z: torch.Tensor, stage: str, grip: torch.Tensor | float | None) -> torch.Tensor:
        """What ``stage``'s Q and V read: z, with the normalised gripper command last executed where they read it.

        ``grip`` is that command, 0 open or 1 shut (a float for every row, or a tensor (B,) of
        them); None, not known, reads as halfway (0 once normalised).
        """
        if not self.reads_memory(stage):
            return z
        return append_memory(z, 0.0 if grip is None else grip_signal(torch.as_tensor(grip, dtype=z.dtype)))

    def classifier_input(self, z: torch.Tensor, stage: str) -> torch.Tensor:
        """What ``stage``'s classifier reads of a latent: z alone, any gripper memory it carries cut off."""
        return z if self.pixels else z[..., : self.latent_dim_of(skill_of(stage))]

    def latent_dim_of(self, skill: str) -> int:
        """The width of the latent a skill's heads and f_T read: z, and its own cue or the model's."""
        cue = self.cue_of(skill)
        return self.cfg.z_dim + (cue.dim if cue is not None else 0)

    def cue_of(self, skill: str) -> ColourCue | None:
        """The colour cue a skill's latent has: its own, else the model's (None: z alone)."""
        own = self.cue_own
        return own[skill] if skill in own else self.cue  # type: ignore[return-value]  # noqa: SIM401 (ModuleDict has no .get)

    def set_cue(self, skill: str, cue: ColourCue | None) -> None:
        """Give a skill a fitted colour cue of its own (a copy), or with None take it back.

        Its heads and f_T must then be its own too: they read the wider latent.
        """
        if cue is None:
            if skill in self.cue_own:
                del self.cue_own[skill]
            return
        if not cue.is_fitted:
            raise ValueError("a skill's own colour cue must be fitted")
        self.cue_own[skill] = copy.deepcopy(cue)

    @property
    def own_cues(self) -> list[str]:
        return list(self.cue_own)

    def dynamics(self, stage: str) -> Dynamics:
        """The f_T that MPC rolls for a stage ``"<skill>/<stage>"``: the skill's own, else the shared one."""
        skill, own = skill_of(stage), self.f_T_own
        return own[skill] if skill in own else self.f_T  # type: ignore[return-value]  # noqa: SIM401 (ModuleDict has no .get)

    def stages_of(self, skill: str) -> list[str]:
        return [s for s in self.stages if skill_of(s) == skill]

    def members(self, stage: str) -> list[str]:
        """The heads that act for ``stage``: its own, then its ensemble members' (``checkpoint.add_members``).

        A skill with members (ours, not the paper's) reads each stage's success probability as
        the mean of its members' classifiers, and Eq. 5 scores a candidate by the mean of its
        members' scores, each through its own f_T (``mpc.select_action``).
        """
        found, i = [stage], 1
        while _key(member_stage(stage, i)) in self.f_R:
            found.append(member_stage(stage, i))
            i += 1
        return found

    @property
    def own_dynamics(self) -> list[str]:
        return list(self.f_T_own)

    def set_dynamics(self, skill: str, f_T: Dynamics) -> None:
        """Give a skill its own f_T (a copy of ``f_T``)."""
        self.f_T_own[skill] = copy.deepcopy(f_T)

    def remove_stage(self, stage: str) -> None:
        for part in HEAD_PARTS:
            del getattr(self, part)[_key(stage)]

    def copy_stage(self, stage: str, other: EmberModel, as_stage: str | None = None) -> None:
        """Give a stage (or ``as_stage``) the heads ``other`` has for ``stage`` (same shapes), replacing any."""
        mine = as_stage or stage
        self.add_stage(mine)
        for part in HEAD_PARTS:
            getattr(self, part)[_key(mine)].load_state_dict(getattr(other, part)[_key(stage)].state_dict())

    def R(self, stage: str) -> LatentHead | PixelHead:
        return self.f_R[_key(stage)]  # type: ignore[return-value]

    def Q(self, stage: str, target: bool = False) -> LatentHead | PixelHead:
        return (self.f_Q_target if target else self.f_Q)[_key(stage)]  # type: ignore[return-value]

    def V(self, stage: str) -> LatentHead:
        return self.f_V[_key(stage)]  # type: ignore[return-value]

    # -- the latent -----------------------------------------------------------------------------

    @torch.no_grad()
    def encode(self, obs: torch.Tensor | np.ndarray, skill: str | None = None) -> torch.Tensor:
        """z_t: the posterior mean of f_enc for uint8 observations (B, n_cameras, H, W, 3), the cue appended.

        The latent ``skill``'s heads read: with its own cue where it has one (``cue_own``), else
        the model's. For ``ember-no-vae`` there is no latent: the scaled pixels themselves are returned.
        """
        x = to_input(obs)
        if self.pixels:
            return x
        mu, _ = self.f_enc(x)
        return self._latent(mu, x, skill)

    @torch.no_grad()
    def latents(self, obs: torch.Tensor | np.ndarray, stages: list[str]) -> dict[str, torch.Tensor]:
        """Per stage, the latent its heads read (``encode(obs, skill)``), f_enc run once."""
        x = to_input(obs)
        if self.pixels:
            return dict.fromkeys(stages, x)
        mu, _ = self.f_enc(x)
        # None: the model's own latent, shared by every skill without a cue of its own
        keys = {s: skill_of(s) if skill_of(s) in self.cue_own else None for s in stages}
        z = {k: self._latent(mu, x, k) for k in set(keys.values())}
        return {s: z[k] for s, k in keys.items()}

    def _latent(self, mu: torch.Tensor, x: torch.Tensor, skill: str | None) -> torch.Tensor:
        if skill is not None and skill in self.cue_own:
            return torch.cat([mu, self.cue_own[skill](x)], dim=-1)
        return self.with_cue(mu, x)

    def with_cue(self, mu: torch.Tensor, x: torch.Tensor) -> torch.Tensor:
        """The latent f_T and the heads read: f_enc's mean of float images x, and the cue of x when there is one."""
        if self.cue is None:
            return mu
        if not self.cue.is_fitted:  # weights saved by a run stopped before its pretraining fitted the cue
            raise BadInput(
                Problem("these weights' colour cue was never fitted; resume their run with `ember-tamp train`")
            )
        return torch.cat([mu, self.cue(x).detach()], dim=-1)

    @torch.no_grad()
    def success_logit(self, z: torch.Tensor, stage: str) -> torch.Tensor:
        """f_R^k(z) as a logit: the stage's own, or the logit of its ensemble members' mean probability.

        The mean is taken in log space, log mean p - log mean (1 - p), so it stays exact where the
        members are sure; the grounding's ``--stages`` binding reads it, and ``success_prob`` is
        its sigmoid.
        """
        z = self.classifier_input(z, stage)
        members = self.members(stage)
        if len(members) == 1:
            logit: torch.Tensor = self.R(stage)(z)
            return logit
        x = torch.stack([self.R(m)(z) for m in members])
        return torch.logsumexp(nn.functional.logsigmoid(x), 0) - torch.logsumexp(nn.functional.logsigmoid(-x), 0)

    @torch.no_grad()
    def success_prob(self, z: torch.Tensor, stage: str) -> torch.Tensor:
        """f_R^k(z) as a probability (the mean of its ensemble members', where it has them)."""
        return torch.sigmoid(self.success_logit(z, stage))

    @torch.no_grad()
    def update_targets(self, tau: float) -> None:
        for k, q in self.f_Q.items():
            for p_t, p in zip(self.f_Q_target[k].parameters(), q.parameters(), strict=True):
                p_t.mul_(1 - tau).add_(p, alpha=tau)
