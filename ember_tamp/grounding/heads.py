"""Grounding heads: a CNN of its own that reads the registry's atoms from the pixels.

The paper grounds a predicate with the success classifier of the skill that adds it. Those
classifiers learn to tell a person's success examples from the robot's own frames, and for the
object atoms they read "this skill just ended" rather than "an item rests on the desk" (the
audit in docs/journal.md). A binding with ``head: true`` is read instead by one multi-label CNN
fitted to labelled frames: four cameras through one shared convolutional trunk, their features
side by side, one logit per atom, a cross-entropy only where the atom is judged (``visible``).

The frames come from scripted runs of every skill row and task start and, with
``HeadsConfig.chains``, from tasks run through by the executive with the oracle's skills (the
states a task is grounded in), on the **train** objects (``sim.oracle``; the robot's skills
never see them), labelled by the simulator's truth, which
stands in for the few thousand frames a person would label on a robot. The validation objects
fit each atom's Platt scaling, stored with the weights; the test objects are left to the audit.
Collection writes one chunk per row and task, fitting checkpoints every ``checkpoint_every``
steps, both atomically, so an interrupted ``train-grounding`` resumes where it stopped.
"""

from __future__ import annotations

import functools
import json
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

import numpy as np
import torch
from pydantic import BaseModel, ConfigDict, Field
from safetensors import safe_open
from safetensors.torch import save_file
from torch import nn

from ember_tamp import paths
from ember_tamp.atomic import write_via
from ember_tamp.errors import BadInput, Problem, closest
from ember_tamp.grounding.calibration import Platt, fit_platt
from ember_tamp.grounding.registry import Binding, literal_atom
from ember_tamp.yamlmodel import load_model

KIND = "ember-tamp grounding heads"
DEFAULT = paths.ROOT / "weights" / "grounding.safetensors"


class HeadsConfig(BaseModel):
    """What ``train-grounding`` records and how it fits; stored in the weights' metadata.

    A run's frames are kept while ``FRAME_FIELDS`` stay; a change to how it fits starts the fit
    over on the same frames, and ``steps`` beyond the checkpoint's continue it.
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    channels: tuple[int, ...] = (16, 32, 64, 64)
    hidden: int = 256
    episodes: int = 200  # per skill row and task, train objects
    val_episodes: int = 8  # per skill row and task, validation objects (their F1 is reported)
    every: int = 4  # a frame every this many scripted steps
    random_steps: int = 8  # random actions after each scripted run, a frame every second one
    # Chains: per task, episodes that run the task through, skill after skill, as the executive
    # does with the oracle's skills and the truth's grounding (the planner from the true state,
    # the arm home after every skill); a frame every ``chain_every`` steps and one at home after
    # every skill, the states a task's groundings are made in. 0 records none (the ninth session's
    # frames).
    chains: int = 0
    val_chains: int = 0
    chain_every: int = 8
    # A frame at each skill's last step too, before the arm goes home: the frame the executive's
    # ``ground_at: both`` (its default) reads beside the one at home, and where it reads the atoms
    # the cameras cannot see from home (``home: false``: an item in the cabinet, a marker in its
    # holder). Off, a chain has such a frame only when a skill happens to end on a ``chain_every``.
    chain_ends: bool = False
    # How a chain's skill ends: ``truth``, as soon as the truth sees its effects (the oracle's own
    # Table 2 runs); ``script``, when its scripted controller is done, as in a run grounded by a
    # learned grounding, which the oracle cannot consult (``eval tasks --methods oracle-grounded``:
    # the hand has drawn back from what it placed). The truth still grounds between skills.
    chain_stop: Literal["truth", "script"] = "truth"
    # The chance that a chain's insert-marker is aimed 3-6 cm off the holder's centre, so the
    # marker is let go beside the cup or on its rim and the executive replans (frames of a marker
    # that is not inserted, near the holder). Its draws have a generator of their own: 0 records
    # the same frames as before.
    chain_miss: float = Field(0.0, ge=0.0, le=1.0)
    noisy: float = 0.5  # the share of a row's episodes whose scripted actions are perturbed
    noise: float = 0.3  # in those, the chance that a step's action is a uniformly random one
    steps: int = 12000
    batch: int = 64
    lr: float = 1e-3
    shift: int = 3  # pixels of random translation, per camera
    seed: int = 11
    checkpoint_every: int = 500
    # What each atom's Platt scaling is fitted on, on the validation objects either way: "states",
    # the audit's kind of held-out states (the start, middle and end of clean scripted runs, and
    # task starts: ``audit.collect``, as ``calibrate`` uses), or "frames", the run's own
    # validation frames.
    calibration: Literal["states", "frames"] = "states"
    calibration_seed: int = 1
    calibration_trials: int = 6

    @classmethod
    def load(cls, path: Path | None, **overrides: Any) -> HeadsConfig:
        """Defaults, then a YAML file if given, then ``overrides``; BadInput names what is wrong."""
        if path is None:
            return cls(**overrides)
        return load_model(cls, path, "no such configuration file", "expected a mapping of HeadsConfig", **overrides)


FRAME_FIELDS = (
    "episodes",
    "val_episodes",
    "every",
    "random_steps",
    "noisy",
    "noise",
    "seed",
    "chains",
    "val_chains",
    "chain_every",
    "chain_ends",
    "chain_stop",
    "chain_miss",
)
#: The version of the code that records a run's frames, kept beside its configuration: frames
#: recorded by another version are not resumed (``train-grounding`` asks for ``--fresh``), since
#: no configuration field says that the recording itself changed. A run recorded before the
#: version was kept is version 1. 2: the arm's return between a chain's skills waits for fingers
#: just told to open (docs/journal.md, "A fiftieth session").
RECORDER = 2
RESUMING_FIELDS = ("steps", "checkpoint_every")
CALIBRATION_FIELDS = ("calibration", "calibration_seed", "calibration_trials")


class GroundingNet(nn.Module):
    """One conv trunk shared by the cameras, their features concatenated, one logit per atom."""

    def __init__(self, n_cameras: int, n_atoms: int, channels: tuple[int, ...], hidden: int, size: int = 64) -> None:
        super().__init__()
        layers: list[nn.Module] = []
        c = 3
        for out in channels:
            layers += [nn.Conv2d(c, out, 4, stride=2, padding=1), nn.ELU()]
            c, size = out, size // 2
        self.trunk = nn.Sequential(*layers, nn.Flatten())
        self.head = nn.Sequential(nn.Linear(n_cameras * c * size * size, hidden), nn.ELU(), nn.Linear(hidden, n_atoms))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        """Float images (B, n_cameras, 3, H, W) in [0, 1] to logits (B, n_atoms)."""
        b, n = x.shape[:2]
        return self.head(self.trunk(x.reshape(b * n, *x.shape[2:])).reshape(b, -1))  # type: ignore[no-any-return]


def to_float(obs: np.ndarray | torch.Tensor) -> torch.Tensor:
    """uint8 (B, n_cameras, H, W, 3) to float (B, n_cameras, 3, H, W) in [0, 1]."""
    return torch.as_tensor(obs).permute(0, 1, 4, 2, 3).float().div_(255.0)


# --- labelled frames -------------------------------------------------------------------------


@dataclass(frozen=True)
class Job:
    """One chunk of labelled frames: a skill row's, a task start's, or a part of a task's chains."""

    kind: Literal["row", "task", "chain"]
    index: int  # the row's or the task's
    name: str  # the chunk's
    episodes: range


CHAIN_PART = 10  # a task's chains are recorded in chunks of this many episodes, side by side


def jobs(split: str, cfg: HeadsConfig) -> list[Job]:
    """Every chunk of ``split``, in a fixed order: skill rows, task starts, then tasks' chains."""
    from sim import samplers

    n = cfg.episodes if split == "train" else cfg.val_episodes
    out = [Job("row", r, row, range(n)) for r, row in enumerate(samplers.SKILL_ROWS)]
    out += [Job("task", t, task, range(n)) for t, task in enumerate(samplers.TASKS)]
    chains = cfg.chains if split == "train" else cfg.val_chains
    for t, task in enumerate(samplers.TASKS):
        for first in range(0, chains, CHAIN_PART):
            part = range(first, min(first + CHAIN_PART, chains))
            out.append(Job("chain", t, f"chain-{task}-{first // CHAIN_PART}", part))
    return out


def chunk_path(folder: Path, split: str, name: str) -> Path:
    return folder / "frames" / split / f"{name.replace('/', '__')}.npz"


class _Frames:
    """Rendered observations of a scene and their true atoms, as a chunk stores them."""

    def __init__(self, scene: Any) -> None:
        self.scene = scene
        self.obs: list[np.ndarray] = []
        self.labels: list[str] = []

    def record(self) -> None:
        from sim import truth

        self.obs.append(self.scene.render())
        self.labels.append("|".join(sorted(truth.ground_truth(self.scene))))

    def chunk(self) -> tuple[np.ndarray, list[str]]:
        return np.stack(self.obs), self.labels


def record_job(job: Job, split: str, cfg: HeadsConfig, cameras: tuple[str, ...]) -> tuple[np.ndarray, list[str]]:
    """Labelled frames of one row (scripted runs, then random steps) or task (its starts, random steps).

    A ``noisy`` share of a row's runs replaces each scripted action with a uniformly random one
    with probability ``noise``: the scripted controller, which reads the scene, then recovers,
    and items are knocked, dropped and regrasped as in a learning robot's own trajectories.
    """
    from ember_tamp.learning.models import ActionSpace
    from sim import oracle, samplers
    from sim.scene import DeskScene

    kind, index, name, episodes = job.kind, job.index, job.name, len(job.episodes)
    seed = cfg.seed + (0 if split == "train" else 1)
    space = ActionSpace()
    g = torch.Generator().manual_seed(seed * 1000 + index + (100 if kind == "task" else 0))
    with DeskScene(cameras=cameras) as scene:
        frames = _Frames(scene)
        record = frames.record
        for i in range(episodes):
            if kind == "row":
                rng = np.random.default_rng([seed, 1000 + index, i])
                start = samplers.sample_skill(scene, name, rng, split)
                assert start.action is not None
                record()
                controller = oracle.ORACLES[start.action](scene, start.targets)
                noisy = i >= round(episodes * (1.0 - cfg.noisy))
                for k, action in enumerate(controller, start=1):
                    if k > 100:
                        break
                    if noisy and float(torch.rand(1, generator=g)) < cfg.noise:
                        action = space.sample(1, g)[0].numpy()
                    scene.step(action)
                    if k % cfg.every == 0:
                        record()
                record()
                after = cfg.random_steps
            else:
                samplers.sample_task(scene, name, np.random.default_rng([seed, 2000 + index, i]), split)
                record()
                after = cfg.random_steps + cfg.random_steps // 2
            for s in range(after):
                scene.step(space.sample(1, g)[0].numpy())
                if s % 2:
                    record()
    return frames.chunk()


def record_chains(job: Job, split: str, cfg: HeadsConfig, cameras: tuple[str, ...]) -> tuple[np.ndarray, list[str]]:
    """Labelled frames of a task run through by the executive, the oracle's skills, the truth's grounding.

    The executive itself runs each episode (Algorithm 2 with the truth's grounding: skills'
    scripted preludes, step budgets, the arm home after every skill, replanning), its skills the
    oracle's, in a ``noisy`` share of the episodes perturbed as a row's. A frame wherever the
    executive grounds (the start, and at home after every skill: the states a task's groundings
    are made in, with items wherever its earlier skills left them) and every ``chain_every``
    control steps between; with ``chain_ends``, also each skill's last frame, before the arm's
    return (where ``ground_at: both`` reads the atoms not seen from home). With ``chain_stop:
    script`` a skill runs until its script is done, not until the truth sees its effects; with
    ``chain_miss``, that share of the insertions is aimed beside the holder.
    """
    from ember_tamp import paths
    from ember_tamp.execution.executive import Executive
    from ember_tamp.execution.executors import PerturbedOracle
    from ember_tamp.learning.models import ActionSpace
    from ember_tamp.planning.service import PlanningService
    from ember_tamp.skillspec import load_skills
    from sim import oracle, samplers
    from sim.scene import DeskScene

    task = samplers.TASKS[job.index]
    seed = cfg.seed + (0 if split == "train" else 1)
    total = cfg.chains if split == "train" else cfg.val_chains
    g = torch.Generator().manual_seed(seed * 100000 + job.index * 1000 + job.episodes.start + 200)
    space = ActionSpace()
    service = PlanningService(paths.DOMAIN, paths.GOALS / f"{task}.pddl")
    skills = load_skills()
    with DeskScene(cameras=cameras) as scene:
        frames = _Frames(scene)

        class Recording(Executive):
            def ground(self, predicted: frozenset[str], *args: Any) -> tuple[frozenset[str], list[str]]:
                frames.record()
                return super().ground(predicted, *args)

            def _act(self, action: np.ndarray, skill: str, stage: str | None) -> None:
                super()._act(action, skill, stage)
                if self.t % cfg.chain_every == 0:
                    frames.record()

            def _effects_seen(self, step: Any) -> bool:
                return cfg.chain_stop == "truth" and super()._effects_seen(step)

            def arm_reset(self) -> None:
                if cfg.chain_ends:
                    frames.record()  # the skill's last frame, as the executive renders it for `both`
                super().arm_reset()

        class Missing(PerturbedOracle):
            """The perturbed oracle, its insertions aimed beside the holder with chance ``chain_miss``."""

            name = "oracle-missing"

            def begin(self, step: Any, spec: Any, scene: Any | None) -> None:
                super().begin(step, spec, scene)
                if spec.action == "insert-marker" and cfg.chain_miss and misses.random() < cfg.chain_miss:
                    assert scene is not None, "the oracle reads the simulator"
                    angle, radius = misses.uniform(0.0, 2.0 * np.pi), misses.uniform(0.03, 0.06)
                    aim = (radius * float(np.cos(angle)), radius * float(np.sin(angle)))
                    self._controller = oracle.insert_marker(scene, miss=aim)  # it inserts the marker held

        misses = np.random.default_rng([seed, 7000 + job.index, job.episodes.start])
        for i in job.episodes:
            samplers.sample_task(scene, task, np.random.default_rng([seed, 3000 + job.index, i]), split)
            noise = cfg.noise if i >= round(total * (1.0 - cfg.noisy)) else 0.0
            # Grounded where the chains' frames say (after the arm's return), whatever the default.
            executor = Missing(noise, g, space)
            Recording(scene, service, skills, executor, grounding="truth", ground_at="home").run()
    return frames.chunk()


def _save_npz(path: Path, obs: np.ndarray, labels: np.ndarray) -> None:
    def write(tmp: str) -> None:
        with open(tmp, "wb") as fh:
            np.savez(fh, obs=obs, labels=labels)

    write_via(path, write)


def collect(
    folder: Path, split: str, cfg: HeadsConfig, cameras: tuple[str, ...], workers: int = 1
) -> Iterator[tuple[str, int, bool]]:
    """Write every job's chunk not written yet; yield (name, frames, whether it was new).

    With ``workers`` > 1, that many processes record the missing chunks side by side.
    """
    todo = []
    for job in jobs(split, cfg):
        path = chunk_path(folder, split, job.name)
        if path.exists():
            with np.load(path) as d:
                yield job.name, len(d["labels"]), False
        else:
            todo.append((job, split, cfg, cameras, path))
    todo.sort(key=lambda t: t[0].kind != "chain")  # the longest chunks first, so the workers end together
    if workers <= 1:
        for args in todo:
            yield _record_chunk(*args)
        return
    from concurrent.futures import ProcessPoolExecutor

    with ProcessPoolExecutor(workers) as pool:
        futures = [pool.submit(_record_chunk, *args) for args in todo]
        for f in futures:
            yield f.result()


def _record_chunk(
    job: Job, split: str, cfg: HeadsConfig, cameras: tuple[str, ...], path: Path
) -> tuple[str, int, bool]:
    obs, labels = (record_chains if job.kind == "chain" else record_job)(job, split, cfg, cameras)
    _save_npz(path, obs, np.array(labels))
    return job.name, len(labels), True


def load_frames(folder: Path, split: str, cfg: HeadsConfig) -> tuple[np.ndarray, list[frozenset[str]]]:
    """Every chunk of a split, in the jobs' order: observations and their true atoms."""
    obs, labels = [], []
    for job in jobs(split, cfg):
        with np.load(chunk_path(folder, split, job.name)) as d:
            obs.append(d["obs"])
            labels += [frozenset(s.split("|")) - {""} for s in d["labels"]]
    return np.concatenate(obs), labels


def count_frames(folder: Path, split: str, cfg: HeadsConfig) -> int:
    """How many frames a split's chunks hold (their labels only are read)."""
    total = 0
    for job in jobs(split, cfg):
        with np.load(chunk_path(folder, split, job.name)) as d:
            total += len(d["labels"])
    return total


def targets(labels: list[frozenset[str]], bindings: list[Binding]) -> tuple[torch.Tensor, torch.Tensor]:
    """(holds, judged) as float (n_frames, n_atoms): the truth, and where the cameras can see it."""
    from ember_tamp.grounding.belief import visible

    y = [[any(b.matches(a) for a in t) for b in bindings] for t in labels]
    m = [[visible(b.atom, t) for b in bindings] for t in labels]
    return torch.tensor(y, dtype=torch.float32), torch.tensor(m, dtype=torch.float32)


# --- fitting ---------------------------------------------------------------------------------


def augment(x: torch.Tensor, shift: int, g: torch.Generator) -> torch.Tensor:
    """A random translation of up to ``shift`` pixels per camera image, and a brightness jitter."""
    b, n, c, h, w = x.shape
    flat = x.reshape(b * n, c, h, w)
    pad = nn.functional.pad(flat, (shift,) * 4, mode="replicate")
    dx, dy = torch.randint(0, 2 * shift + 1, (2, b * n), generator=g)
    rows = (torch.arange(h)[None, :] + dy[:, None])[:, None, :, None]
    cols = (torch.arange(w)[None, :] + dx[:, None])[:, None, None, :]
    out = pad[torch.arange(b * n)[:, None, None, None], torch.arange(c)[None, :, None, None], rows, cols]
    gain = 0.9 + 0.2 * torch.rand(b * n, 1, 1, 1, generator=g)
    return (out * gain).clamp_(0.0, 1.0).reshape(b, n, c, h, w)


def fit(
    folder: Path,
    bindings: list[Binding],
    cameras: tuple[str, ...],
    cfg: HeadsConfig,
    progress: Callable[[int, float], None] | None = None,
) -> GroundingNet:
    """Fit the heads on the train frames of ``folder``, resuming from its checkpoint."""
    obs, labels = load_frames(folder, "train", cfg)
    y, m = targets(labels, bindings)
    torch.manual_seed(cfg.seed)
    net = GroundingNet(len(cameras), len(bindings), cfg.channels, cfg.hidden, obs.shape[2])
    opt = torch.optim.Adam(net.parameters(), cfg.lr)
    g = torch.Generator().manual_seed(cfg.seed)
    ckpt = folder / "heads.ckpt.pt"
    step = 0
    recipe = cfg.model_dump(mode="json", exclude=set(RESUMING_FIELDS + CALIBRATION_FIELDS))
    state = torch.load(ckpt, weights_only=False) if ckpt.exists() else None
    if state is not None and state.get("recipe") != recipe:
        state = None  # fitted another way: start over on the same frames
    if state is not None:
        net.load_state_dict(state["net"])
        opt.load_state_dict(state["opt"])
        g.set_state(state["generator"])
        step = int(state["step"])
    while step < cfg.steps:
        i = torch.randint(len(obs), (cfg.batch,), generator=g)
        x = augment(to_float(obs[i.numpy()]), cfg.shift, g)
        loss = nn.functional.binary_cross_entropy_with_logits(net(x), y[i], reduction="none")
        loss = (loss * m[i]).sum() / m[i].sum().clamp(min=1.0)
        opt.zero_grad()
        loss.backward()  # type: ignore[no-untyped-call]
        opt.step()
        step += 1
        if step % cfg.checkpoint_every == 0 or step == cfg.steps:
            saved = {
                "net": net.state_dict(),
                "opt": opt.state_dict(),
                "generator": g.get_state(),
                "step": step,
                "recipe": recipe,
            }
            write_via(ckpt, functools.partial(torch.save, saved))
            if progress is not None:
                progress(step, loss.item())
    return net.eval()


@torch.no_grad()
def predict(net: GroundingNet, obs: np.ndarray, batch: int = 128) -> np.ndarray:
    """Raw logits (B, n_atoms) for uint8 observations."""
    return torch.cat([net(to_float(obs[i : i + batch])) for i in range(0, len(obs), batch)]).numpy()


def held_out_states(
    cameras: tuple[str, ...], split: str, seed: int, trials: int
) -> tuple[np.ndarray, list[frozenset[str]]]:
    """The audit's kind of held-out states (``audit.collect``) and their true atoms."""
    from ember_tamp.grounding.audit import collect as collect_states

    states = collect_states(cameras, split, seed, trials)
    return np.stack([s[0] for s in states]), [s[1] for s in states]


def _per_atom(
    net: GroundingNet, obs: np.ndarray, labels: list[frozenset[str]], bindings: list[Binding]
) -> Iterator[tuple[Binding, np.ndarray, np.ndarray]]:
    """Each atom's raw logits and truth on the frames where it is judged (one forward pass)."""
    logits = predict(net, obs)
    y, m = targets(labels, bindings)
    for j, b in enumerate(bindings):
        judged = m[:, j].numpy() > 0
        yield b, logits[judged, j], y[:, j].numpy()[judged] > 0


def _f1(platt: Platt, logits: np.ndarray, truth: np.ndarray) -> float | None:
    from ember_tamp.grounding.audit import f1

    score = f1(platt.scale * logits + platt.bias > 0, truth)
    return None if score is None else round(score, 3)


def calibrate(
    net: GroundingNet, obs: np.ndarray, labels: list[frozenset[str]], bindings: list[Binding]
) -> tuple[dict[str, Platt], dict[str, float | None]]:
    """Each atom's Platt scaling on labelled (validation) frames where it is judged, and its F1 there.

    The F1 is read through the fitted scaling (None for an atom that neither holds nor fires).
    """
    platt: dict[str, Platt] = {}
    there: dict[str, float | None] = {}
    for b, logits, truth in _per_atom(net, obs, labels, bindings):
        platt[b.atom] = fit_platt(logits, truth)
        there[b.atom] = _f1(platt[b.atom], logits, truth)
    return platt, there


def scores(
    net: GroundingNet, obs: np.ndarray, labels: list[frozenset[str]], bindings: list[Binding], platt: dict[str, Platt]
) -> dict[str, float | None]:
    """Each atom's F1 on other labelled frames through ``platt`` (None where it neither holds nor fires)."""
    return {b.atom: _f1(platt[b.atom], logits, truth) for b, logits, truth in _per_atom(net, obs, labels, bindings)}


# --- the weights file ------------------------------------------------------------------------


def save(
    net: GroundingNet,
    path: Path,
    atoms: list[str],
    cameras: tuple[str, ...],
    domain_sha256: str,
    cfg: HeadsConfig,
    platt: dict[str, Platt],
    **provenance: Any,
) -> None:
    """fp16 weights and their metadata, written atomically."""
    tensors = {k: v.half().contiguous() for k, v in net.state_dict().items()}
    meta = {
        "kind": KIND,
        "domain_sha256": domain_sha256,
        "cameras": list(cameras),
        "atoms": atoms,
        "config": cfg.model_dump(mode="json"),
        "calibration": _stored(platt),
        **provenance,
    }
    _write(path, tensors, meta)


def _stored(platt: dict[str, Platt]) -> dict[str, list[float]]:
    """The calibration as the file's metadata holds it: atom to [scale, bias]."""
    return {a: [p.scale, p.bias] for a, p in platt.items()}


def _write(path: Path, tensors: dict[str, torch.Tensor], meta: dict[str, Any]) -> None:
    write_via(path, lambda tmp: save_file(tensors, tmp, metadata={"ember_tamp": json.dumps(meta)}))


class Heads:
    """Loaded grounding heads: calibrated logits of the atoms they were fitted for."""

    def __init__(self, net: GroundingNet, atoms: list[str], cameras: tuple[str, ...], platt: dict[str, Platt]) -> None:
        self.net, self.atoms, self.cameras, self.platt = net.eval(), atoms, cameras, platt
        self.scale = torch.tensor([platt[a].scale if a in platt else 1.0 for a in atoms])
        self.bias = torch.tensor([platt[a].bias if a in platt else 0.0 for a in atoms])

    def require(self, cameras: tuple[str, ...], atoms: list[str], path: Path | None = None) -> None:
        """BadInput (exit 2, the mismatch named) unless they see ``cameras`` and have every atom."""
        if tuple(self.cameras) != tuple(cameras):
            seen = f"the heads see cameras {list(self.cameras)}; the weights see {list(cameras)}"
            raise BadInput(Problem(seen, path))
        missing = [a for a in atoms if a not in self.atoms]
        if missing:
            hint = closest(missing[0], self.atoms)
            raise BadInput(Problem(f"the heads have no output for {', '.join(missing)}", path, hint=hint))

    @torch.no_grad()
    def logits(self, obs: np.ndarray) -> dict[str, np.ndarray]:
        """Each atom's calibrated logit for a batch of observations (B, n_cameras, H, W, 3)."""
        z = (self.net(to_float(obs)) * self.scale + self.bias).numpy()
        return {a: z[:, j] for j, a in enumerate(self.atoms)}


def _open(path: Path) -> tuple[dict[str, torch.Tensor], dict[str, Any]]:
    """The tensors (as stored) and metadata of a heads file; BadInput if missing or not heads."""
    if not path.exists():
        raise BadInput(
            Problem(
                "no grounding heads here; fit them with `ember-tamp train-grounding`, or read every atom "
                "by the skills' classifiers with `--stages`",
                path,
            )
        )
    try:
        with safe_open(str(path), "pt") as fh:  # type: ignore[no-untyped-call]
            meta = json.loads((fh.metadata() or {}).get("ember_tamp", "{}"))
            tensors = {k: fh.get_tensor(k) for k in fh.keys()}  # noqa: SIM118 (safe_open has no iterator)
    except Exception as exc:  # safetensors raises several kinds for a bad file
        raise BadInput(Problem(f"not a safetensors file ({exc})", path)) from None
    if meta.get("kind") != KIND:
        raise BadInput(Problem(f"not grounding heads (its kind is {meta.get('kind')!r}, expected {KIND!r})", path))
    return tensors, meta


def read(path: Path) -> tuple[GroundingNet, dict[str, Any]]:
    """The network and metadata of a heads file; BadInput for a missing file or one that is not heads."""
    tensors, meta = _open(path)
    cfg = HeadsConfig(**meta["config"])
    net = GroundingNet(len(meta["cameras"]), len(meta["atoms"]), cfg.channels, cfg.hidden)
    net.load_state_dict({k: v.float() for k, v in tensors.items()})
    return net.eval(), meta


def recalibrate(path: Path, platt: dict[str, Platt], config: dict[str, Any], **provenance: Any) -> None:
    """Rewrite a heads file's calibration in place, atomically, bit for bit the same weights.

    ``config`` updates the stored configuration's calibration fields, ``provenance`` the rest;
    the validation frames' F1, read through the old scaling, is dropped.
    """
    tensors, meta = _open(path)
    meta.pop("val_f1", None)
    meta = {**meta, "config": {**meta["config"], **config}, "calibration": _stored(platt), **provenance}
    _write(path, tensors, meta)


def literals_held(heads: Heads, literals: list[str], obs: np.ndarray, batch: int = 128) -> np.ndarray:
    """Per observation (B, n_cameras, H, W, 3), whether the heads read every literal as holding (bool, B).

    A literal is an atom the heads have an output for, or ``(not ATOM)``; it holds at p > 0.5 (its
    calibrated logit above 0, or for a negation below 0). What ``reward: grounding`` rewards.
    """
    read = [literal_atom(lit) for lit in literals]
    held = np.ones(len(obs), dtype=bool)
    for i in range(0, len(obs), batch):
        logits = heads.logits(np.array(obs[i : i + batch]))  # a copy: D's frames are read-only memory maps
        for atom, positive in read:
            held[i : i + batch] &= (logits[atom] > 0.0) == positive
    return held


def load(path: Path, cameras: tuple[str, ...], atoms: list[str]) -> Heads:
    """The heads at ``path``, refused (exit 2, the mismatch named) for other cameras or without an atom.

    The heads read atoms, which the simulator's truth (or a person) defines, not the domain's
    actions: heads fitted for an earlier version of the domain still serve every atom they have
    an output for (the file records the domain's SHA-256, but it is not required), so adding a
    skill does not refit them; a new atom is read by its stages until ``train-grounding`` fits it.
    """
    net, meta = read(path)
    platt = {a: Platt(scale=s, bias=b) for a, (s, b) in meta["calibration"].items()}
    heads = Heads(net, list(meta["atoms"]), tuple(meta["cameras"]), platt)
    heads.require(cameras, atoms, path)
    return heads
