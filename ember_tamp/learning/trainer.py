"""Algorithm 1: learn the skills one after another, from the robot's own data and examples.

For each skill: collect a trajectory (H steps) with latent MPC plus exploration noise, append
it to the shared dataset D, take J gradient steps on the VAE and dynamics (Eqs. 1-2), every
stage's classifier (Eq. 3) and Q-function (Eq. 4); stop when the skill's own final-stage
classifier says the target success rate is reached over the last trajectories (or at the
trajectory budget). The simulator's ground-truth success is logged beside it, never used.
(With ``label_queries`` a person's answers about a few frames are data the learner reads; in
the simulator the stages' own check stands in for that person, as it does for the examples.)

With ``schedule: frozen-latent`` (our CPU schedule, docs/learning.md) the shared model is
learned first: random-action trajectories of every skill are collected into D and the VAE and
f_T are trained on them; the encoder is then frozen, every frame's latent cached, and each
skill's loop trains f_T and that skill's heads on latents only.

D holds only what the learner itself collected, exploration included: no oracle or scripted
trajectory enters it. Everything is resumable: the run directory holds the dataset, the weights
(safetensors), the optimiser, the random streams, the per-skill progress and a JSONL log; a run
stopped and resumed ends as an unbroken one would.
"""

from __future__ import annotations

import json
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import torch
from pydantic import ValidationError

from ember_tamp.atomic import write_text, write_via
from ember_tamp.errors import BadInput, Problem, closest
from ember_tamp.evaluation import judge_skill
from ember_tamp.learning import checkpoint, losses
from ember_tamp.learning.config import LearnerConfig, MPCConfig
from ember_tamp.learning.dataset import Episode, EpisodeStore
from ember_tamp.learning.models import (
    ActionSpace,
    EmberModel,
    append_memory,
    grip_signal,
    skill_of,
    windows_to_input,
)
from ember_tamp.learning.policy import EmberPolicy
from ember_tamp.planning.domain import DomainSpec
from ember_tamp.skillspec import SkillSpec

Event = dict[str, Any]


def skill_stages(spec: SkillSpec, cfg: LearnerConfig) -> list[str]:
    """The stage keys a skill trains: all its stages, or only the last for ``ember-skill-reward``."""
    names = [s.name for s in spec.stages]
    if cfg.method == "ember-skill-reward":
        names = names[-1:]
    return [f"{spec.name}/{n}" for n in names]


def skill_config(spec: SkillSpec, cfg: LearnerConfig, mpc: dict[str, Any] | None = None) -> LearnerConfig:
    """The run's configuration with the skill's own MPC settings over it, then ``mpc``'s.

    The skill's are ``skills/<name>.yaml``'s ``mpc``; ``mpc`` is a command line's ``--mpc``.
    """
    update = {**spec.mpc, **(mpc or {})}
    if not update:
        return cfg
    try:
        merged = MPCConfig.model_validate({**cfg.mpc.model_dump(), **update})
    except ValidationError as e:  # each part valid alone (the run's, the skill's, --mpc), not together
        raise BadInput(Problem(f"{spec.name}: MPC settings that conflict: {e.errors()[0]['msg']}")) from None
    problem = spec.skip_problem(merged.skip_stages)
    if problem:  # a command line's --mpc skip_stages naming a stage this skill lacks
        raise BadInput(Problem(f"--mpc: {problem}"))
    return cfg.model_copy(update={"mpc": merged})


BUDGET = ("target_success", "window", "min_trajectories", "max_trajectories", "dataset_updates")
#: Where training trajectories start: may change on resume for the trajectories still to come only.
STARTS = ("reset_start", "reset_jitter_cm", "reset_height_cm", "reset_path", "reset_solve", "reset_schedule")


def _fixed_on_resume(config: dict[str, Any]) -> dict[str, Any]:
    """What must match for a run to resume: its configuration but the stopping rule and the starts."""
    return {k: v for k, v in config.items() if k not in BUDGET + STARTS}


def _starts_changed(then: LearnerConfig, now: LearnerConfig, collected: int) -> list[str]:
    """The start settings that differ where they decided one of the ``collected`` trajectories' starts."""
    if all(then.reset_at(i) == now.reset_at(i) for i in range(collected)):
        return []
    return [k for k in STARTS if getattr(then, k) != getattr(now, k)]


def holdout_folds(D: EpisodeStore, skill: str, windows: list[int]) -> tuple[list[int], list[int]]:
    """``reward_holdout``'s split of a skill's episodes ``windows``: (the Q-functions', the classifiers').

    The classifiers get the skill's 1st, 3rd, 5th, ... trajectory in D (its random-action ones
    counted), the Q-functions the 2nd, 4th, ...: a trajectory's side never changes as D grows.
    Until both sides have an episode, both get all of ``windows``.
    """
    position = {e.index: k for k, e in enumerate(e for e in D.entries if e.skill == skill)}
    q = [i for i in windows if position[i] % 2 == 1]
    neg = [i for i in windows if position[i] % 2 == 0]
    return (q, neg) if q and neg else (windows, [])


def _write_json(path: Path, data: Any) -> None:
    write_text(path, json.dumps(data, indent=1))


def _check_priors(cfg: LearnerConfig, skills: dict[str, SkillSpec]) -> None:
    """Every stage ``classifier_priors`` names must be a stage of a known skill."""
    known = [f"{spec.name}/{st.name}" for spec in skills.values() for st in spec.stages]
    problems = []
    for stage in cfg.classifier_priors:
        if stage not in known:
            hint = closest(stage, known)
            problems.append(
                Problem(
                    f"classifier_priors names {stage!r}, which is no stage of the skills"
                    + (f" (did you mean {hint!r}?)" if hint else "")
                )
            )
    if problems:
        raise BadInput(problems)


# What a run's shared model and its random-action data depend on: a run may start from another
# run's pretraining only when these agree.
DRAW_STRIDE = 1_000_003  # seeds of draw d: the seed + d · this (draw 0: the seed itself)
RNG_FILE = "rng.pt"  # the trainer's random streams at the last checkpoint
CUE_FRAMES = 2000  # frames of D the colour cue is fitted on

PRETRAINING_KEYS = (
    "schedule", "cameras", "image_size", "encoder", "z_dim", "channels", "hidden", "beta", "recon_foreground",
    "lr", "seed", "pretrain_trajectories", "pretrain_updates", "pretrain_batch", "H_train",
)  # fmt: skip


def adopt_pretraining(
    source: Path, run: Path, cfg: LearnerConfig, domain: DomainSpec, warm_start: str | None = None
) -> int:
    """Start a new frozen-latent run from another run's finished pretraining; return the episodes copied.

    The new run gets the source's random-action episodes (the first ones of its D, copied
    atomically one by one) and its shared model (f_enc, f_dec, f_T, as the source has them
    now: f_T may have trained on in the source's skill phase); its heads start fresh. This
    lets the per-skill phase be rerun with another classifier setting without repeating the
    pretraining. ``warm_start`` (exported weights only) names a skill that goes on from the
    weights' heads and its f_T instead of fresh ones (``_adopt_weights``).
    """
    if (run / "progress.json").exists() or (run / "model.safetensors").exists():
        raise BadInput(Problem("--pretrained-from starts a new run, and this one has begun; use --fresh", run))
    if cfg.schedule != "frozen-latent":
        raise BadInput(Problem("--pretrained-from needs schedule: frozen-latent"))
    if source.is_file():
        return _adopt_weights(source, run, cfg, domain, warm_start)
    if warm_start is not None:
        raise BadInput(Problem("--warm-start goes on from exported weights' heads; this is a run directory", source))
    progress_file = source / "progress.json"
    if not progress_file.exists() or not (source / "model.safetensors").exists():
        raise BadInput(Problem("not a run directory (no progress.json and model.safetensors)", source))
    pre = json.loads(progress_file.read_text()).get("_pretrain")
    src_model, meta = checkpoint.load(source / "model.safetensors", domain.sha256, cfg.cameras)
    src_cfg = LearnerConfig.model_validate(meta["config"])
    if pre is None or pre.get("updates", 0) < src_cfg.pretrain_updates:
        raise BadInput(Problem("the source run has not finished its pretraining", source))
    _check_pretraining(src_cfg, cfg, "the source run's")
    src = EpisodeStore(source / "data")
    n = sum(pre["trajectories"].values())
    if len(src) < n:
        raise BadInput(Problem(f"the source run holds {len(src)} episodes, fewer than its {n} random-action ones"))
    dst = EpisodeStore(run / "data")
    for entry in src.entries[len(dst) : n]:  # resumable: an interrupted copy goes on where it stopped
        steps, record = src.steps(entry.index), src.record(entry.index)
        dst.append(
            Episode(
                entry.skill,
                np.array(src.obs(entry.index)),
                steps["actions"],
                steps["stages"],
                record["truth"],
                record["info"],
                steps.get("labels"),
            )
        )
    _save_shared_model(src_model, source, run, cfg, domain)
    _write_json(run / "progress.json", {"_pretrain": _pretrain_state(src_model, cfg, pre)})
    return n


def _check_pretraining(src_cfg: LearnerConfig, cfg: LearnerConfig, whose: str) -> None:
    changed = [k for k in PRETRAINING_KEYS if getattr(src_cfg, k) != getattr(cfg, k)]
    if changed:
        raise BadInput(Problem(f"{whose} pretraining differs from this configuration in {', '.join(changed)}"))


def _shared_model(src_model: EmberModel, cfg: LearnerConfig) -> EmberModel:
    """A new run's model: the source's f_enc, f_dec and f_T, fresh heads.

    A run whose latent differs from the source's (``cue`` on one side only) keeps a fresh f_T,
    which its pretraining then fits on cached latents (``Trainer._pretrain_dynamics``).
    """
    model = EmberModel(cfg)
    parts = shared_parts(model) if _same_latent(src_model.cfg, cfg) else ["f_enc", "f_dec"]
    for part in parts:
        getattr(model, part).load_state_dict(getattr(src_model, part).state_dict())
    return model


def shared_parts(model: EmberModel) -> list[str]:
    """The parts of the shared model: f_enc, f_dec, f_T, and the cue when there is one."""
    return ["f_enc", "f_dec", "f_T"] + (["cue"] if model.cue is not None else [])


def _same_latent(a: LearnerConfig, b: LearnerConfig) -> bool:
    """Whether f_T and the heads of ``a``'s runs read the same latent as ``b``'s."""
    return a.cue == b.cue


def _pretrain_state(src_model: EmberModel, cfg: LearnerConfig, pre: dict[str, Any]) -> dict[str, Any]:
    """``pre`` with f_T's own pretraining owed when the new run's latent is not the source's."""
    return pre if _same_latent(src_model.cfg, cfg) else {**pre, "dynamics_updates": 0}


def _save_shared_model(src_model: EmberModel, source: Path, run: Path, cfg: LearnerConfig, domain: DomainSpec) -> None:
    checkpoint.save(
        _shared_model(src_model, cfg), run / "model.safetensors", domain.sha256, {"pretrained_from": str(source)}
    )


def _adopt_weights(
    source: Path, run: Path, cfg: LearnerConfig, domain: DomainSpec, warm_start: str | None = None
) -> int:
    """A new frozen-latent run on the shared model (f_enc, f_dec, f_T) of exported weights; returns 0.

    Exported weights carry no dataset, so the run collects its random-action episodes afresh
    (``pretrain_trajectories`` for every skill of the registry, as the source's pretraining did)
    and skips the pretraining's updates: the latent is the weights' own, so heads trained here
    can be grafted back into them (``ember-tamp export --skills-from``).

    With ``warm_start`` a skill trains on from where the weights left it: its stages' heads
    (classifier, Q-function, value) are the weights' own, and the run's f_T is the one its MPC
    rolled there (its own, if it was grafted). Its D and optimiser state are gone with the run
    that made the weights, so only the parameters go on. The trajectories it was trained on
    before are kept in the run's record (``_pretrain.warm_start``).
    """
    src_model, meta = checkpoint.load(source, domain.sha256, cfg.cameras)
    _check_pretraining(LearnerConfig.model_validate(meta["config"]), cfg, "these weights'")
    model = _shared_model(src_model, cfg)
    pre: dict[str, Any] = {"trajectories": {}, "updates": cfg.pretrain_updates, "seconds": 0.0, "every_skill": True}
    pre = _pretrain_state(src_model, cfg, pre)
    if warm_start is not None and warm_start in src_model.cue_own:
        raise BadInput(
            Problem(
                f"{warm_start} reads its own colour cue in these weights; train it on from the run it came from", source
            )
        )
    if warm_start is not None and not _same_latent(src_model.cfg, cfg):
        raise BadInput(Problem(f"--warm-start needs the weights' own latent (their cue: {src_model.cfg.cue})", source))
    if warm_start is not None:
        # graft gives the skill the weights' heads and, as its own, the f_T it rolled; a run trains
        # one shared f_T, so that one becomes the run's.
        model = checkpoint.graft(model, src_model, [warm_start], source)
        model.f_T.load_state_dict(model.f_T_own[warm_start].state_dict())
        del model.f_T_own[warm_start]
        earlier = meta.get("training", {}).get(warm_start, {}).get("trajectories", 0)
        pre["warm_start"] = {"skill": warm_start, "from": str(source), "trajectories": earlier}
    checkpoint.save(model, run / "model.safetensors", domain.sha256, {"pretrained_from": str(source)})
    _write_json(run / "progress.json", {"_pretrain": pre})
    return 0


def query_frames(frames: int, k: int) -> list[int]:
    """The frames of a ``frames``-frame episode a person is asked about: ``k``, evenly spaced, the last among them."""
    k = min(k, frames)
    return sorted({frames - 1 - (i * frames) // k for i in range(k)})


def person_labels(reached: list[list[str]], stage_names: list[str], k: int) -> np.ndarray:
    """A person's answers about ``k`` frames of an episode (``query_frames``): which of the skill's stages hold.

    ``reached[t]`` names the stages whose conditions hold at frame t. The simulator's check of
    those conditions stands in for the person (as it does for the example images, which
    ``ember-tamp examples`` renders where the stage holds); a real robot would show the frames
    to someone. Returns int8 (frames, stages): 1 said to hold, 0 said not, -1 not asked.
    """
    labels = np.full((len(reached), len(stage_names)), -1, np.int8)
    for t in query_frames(len(reached), k):
        labels[t] = [name in reached[t] for name in stage_names]
    return labels


class Trainer:
    """Runs Algorithm 1 in a run directory, resuming whatever it finds there."""

    def __init__(
        self,
        cfg: LearnerConfig,
        run: Path,
        domain: DomainSpec,
        skills: dict[str, SkillSpec],
        split: str = "train",
        data: Path | None = None,
    ) -> None:
        """A run in ``run``; its D is ``run/data``, or ``data`` read-only (another run's, for ``DatasetTrainer``)."""
        self.cfg, self.run, self.domain, self.skills, self.split = cfg, run, domain, skills, split
        _check_priors(cfg, skills)
        run.mkdir(parents=True, exist_ok=True)
        self.weights = run / "model.safetensors"
        torch.manual_seed(cfg.seed + DRAW_STRIDE * cfg.draw)
        self.rng = np.random.default_rng([cfg.seed, cfg.draw] if cfg.draw else cfg.seed)
        self.generator = torch.Generator().manual_seed(cfg.seed + DRAW_STRIDE * cfg.draw)
        self.D = EpisodeStore(run / "data") if data is None else EpisodeStore(data, readonly=True)
        self.space = ActionSpace()
        self.progress: dict[str, dict[str, Any]] = {}
        if (run / "progress.json").exists():
            self.progress = json.loads((run / "progress.json").read_text())
        if self.weights.exists():
            self.model, meta = checkpoint.load(self.weights, domain.sha256, cfg.cameras)
            # The saved configuration read with today's defaults: a setting added since the run began
            # takes its default (the behaviour the run had), so an older run still resumes.
            then_cfg = LearnerConfig.model_validate(meta["config"])
            saved, wanted = (_fixed_on_resume(c.model_dump(mode="json")) for c in (then_cfg, cfg))
            collected = max((p["trajectories"] for k, p in self.progress.items() if not k.startswith("_")), default=0)
            changed = sorted(k for k in saved.keys() | wanted.keys() if saved.get(k) != wanted.get(k))
            changed += _starts_changed(then_cfg, cfg, collected)
            if changed:
                raise BadInput(
                    Problem(
                        f"the run was started with another configuration (differs in {', '.join(changed)}); "
                        "use --fresh or the same --config and --set (only the stopping rule, and the starts of the "
                        "trajectories still to come, may change on resume)",
                        self.weights,
                    )
                )
            self.model.cfg = cfg  # a resumed run may have been given a larger budget
        else:
            self.model = EmberModel(cfg)
        # One parameter group for the shared model, then one per stage, in the order stages were
        # added: the same structure whether the run is fresh or resumed.
        base = [*self.model.f_enc.parameters(), *self.model.f_dec.parameters(), *self.model.f_T.parameters()]
        self.opt = torch.optim.Adam([{"params": base}], lr=cfg.lr)
        for stage in self.model.stages:
            self.opt.add_param_group({"params": self._head_params(stage)})
        if (run / "optimizer.pt").exists() and self.weights.exists():
            self.opt.load_state_dict(torch.load(run / "optimizer.pt", weights_only=True))
        if (run / RNG_FILE).exists() and self.weights.exists():
            self._restore_rng(torch.load(run / RNG_FILE, weights_only=True))
        self._examples: dict[str, torch.Tensor] = {}
        self._z_positives: dict[str, torch.Tensor] = {}  # frozen-latent: the examples' latents, and labelled frames'
        self._labels_read: set[int] = set()  # episodes of D whose labelled frames are in _z_positives
        self._labelled: dict[str, int] = {}  # how many labelled frames each stage's positives hold
        self._said: dict[str, dict[int, np.ndarray]] = {}  # per stage: episode -> frames said to hold it (bool)
        self._reached: dict[int, list[list[str]]] = {}  # reward: truth; per episode, the stages held per frame
        self._seen: dict[int, np.ndarray] = {}  # reward: grounding; per episode, the frames the heads read done
        self._reward_heads: Any = None  # reward: grounding; the heads and each skill's effects, loaded at first use
        self._latents: dict[int, tuple[torch.Tensor, torch.Tensor]] = {}  # frozen-latent: (z, a) per episode
        self._scene: Any = None
        self._latched: set[str] = set()  # skills whose mpc.gripper_latch restricts Q's maximum after a release

    # -- Algorithm 1 ----------------------------------------------------------------------------

    def train(self, names: list[str], on_event: Callable[[Event], None] | None = None) -> dict[str, dict[str, Any]]:
        """Learn the named skills in order (skipping any already done); return their progress."""
        emit = on_event or (lambda e: None)
        if self.cfg.reward == "grounding":  # refused now, not after the pretraining's collection
            for name in names:
                self._heads_for(name)
        if self.cfg.schedule == "frozen-latent":
            self._pretrain([self.skills[n] for n in names], emit)
        for name in names:
            self._train_skill(self.skills[name], emit)
        return self.progress

    @property
    def frozen(self) -> bool:
        return self.cfg.schedule == "frozen-latent"

    def _pretrain(self, specs: list[SkillSpec], emit: Callable[[Event], None]) -> None:
        """The shared model first: random-action data of every skill, then Eqs. 1-2 on it."""
        cfg = self.cfg
        state = self.progress.setdefault("_pretrain", {"trajectories": {}, "updates": 0, "seconds": 0.0})
        if state.get("every_skill"):  # begun on exported weights: the random-action data of every skill
            specs = list(self.skills.values())
        for spec in specs:
            while state["trajectories"].get(spec.name, 0) < cfg.pretrain_trajectories:
                t0 = time.perf_counter()
                n = state["trajectories"].get(spec.name, 0)
                episode, _, true = self._collect(spec, [], n, random_actions=True)
                self.D.append(episode)
                state["trajectories"][spec.name] = n + 1
                state["seconds"] += time.perf_counter() - t0
                _write_json(self.run / "progress.json", self.progress)
                emit({"phase": "collect", "skill": spec.name, "trajectory": n + 1, "true": bool(true)})
        self._fit_cue()
        B, L = cfg.pretrain_batch, cfg.mpc.L
        while state["updates"] < cfg.pretrain_updates:
            t0 = time.perf_counter()
            chunk = min(100, cfg.pretrain_updates - state["updates"])
            totals = {"vae": 0.0, "dynamics": 0.0}
            for _ in range(chunk):
                obs, acts = self.D.sample_windows(B, L, self.rng)
                a = self.space.normalize(torch.as_tensor(acts))
                vd = losses.vae_dynamics_loss(self.model, torch.as_tensor(obs), a, cfg.beta, cfg.recon_foreground)
                self.opt.zero_grad(set_to_none=True)
                vd["total"].backward()
                self.opt.step()
                for k in totals:
                    totals[k] += float(vd[k].detach()) / chunk
            state["updates"] += chunk
            state["seconds"] += time.perf_counter() - t0
            self._checkpoint()
            event = {"phase": "pretrain", "updates": state["updates"], "of": cfg.pretrain_updates, **totals}
            self._record(event, emit)
        self._freeze_latent()
        self._pretrain_dynamics(state, emit)

    def _fit_cue(self) -> None:
        """``cue: rare-colour``: fit the cue once, on up to CUE_FRAMES frames of D (the random-action episodes)."""
        cue = self.model.cue
        if cue is None or cue.is_fitted:
            return
        rng = np.random.default_rng([self.cfg.seed, 18])  # its own stream: the run's others draw as without a cue
        picks = [(e.index, t) for e in self.D.entries for t in range(e.length + 1)]
        chosen = rng.choice(len(picks), size=min(CUE_FRAMES, len(picks)), replace=False)
        cue.fit(np.stack([self.D.obs(picks[i][0])[picks[i][1]] for i in sorted(chosen)]))
        self._checkpoint()

    def _pretrain_dynamics(self, state: dict[str, Any], emit: Callable[[Event], None]) -> None:
        """f_T alone (Eq. 2 on cached latents of D), when the run began with a fresh one (``_shared_model``)."""
        cfg = self.cfg
        if "dynamics_updates" not in state:
            return
        usable = [e.index for e in self.D.entries if e.length >= cfg.mpc.L]
        while state["dynamics_updates"] < cfg.pretrain_updates and usable:
            t0 = time.perf_counter()
            chunk = min(100, cfg.pretrain_updates - state["dynamics_updates"])
            total = 0.0
            for _ in range(chunk):
                z, a = self._windows(usable, cfg.pretrain_batch, cfg.mpc.L)
                dyn = self._dynamics_loss(z, a)
                self.opt.zero_grad(set_to_none=True)
                dyn.backward()
                self.opt.step()
                total += float(dyn.detach()) / chunk
            state["dynamics_updates"] += chunk
            state["seconds"] += time.perf_counter() - t0
            self._checkpoint()
            event = {
                "phase": "pretrain-dynamics",
                "updates": state["dynamics_updates"],
                "of": cfg.pretrain_updates,
                "dynamics": total,
            }
            self._record(event, emit)

    def _freeze_latent(self) -> None:
        """The encoder and decoder learn no more: the heads and f_T train on cached latents."""
        self.model.f_enc.requires_grad_(False)
        self.model.f_dec.requires_grad_(False)

    def _record(self, event: Event, emit: Callable[[Event], None]) -> None:
        """One line of the run's ``metrics.jsonl``, then the observer's event."""
        with open(self.run / "metrics.jsonl", "a") as fh:
            fh.write(json.dumps(event) + "\n")
        emit(event)

    def _latent(self, index: int) -> tuple[torch.Tensor, torch.Tensor]:
        """The cached latents (T + 1, z) and normalised actions (T, 5) of one episode of D.

        With ``grip_memory`` each latent carries the gripper command last executed before its
        frame (``EmberModel.with_memory``): the episode's first from its record (the robot's
        command as the skill began; an episode recorded without it takes its first action's),
        then each action's.
        """
        if index not in self._latents:
            obs = self.D.obs(index)
            z = torch.cat([self.model.encode(np.array(obs[i : i + 128])) for i in range(0, len(obs), 128)])
            acts = torch.as_tensor(self.D.steps(index)["actions"])
            a = self.space.normalize(acts)
            if self.cfg.grip_memory:
                first = self.D.record(index)["info"].get("grip", float(acts[0, 4]) if len(acts) else 0.0)
                z = append_memory(z, torch.cat([grip_signal(torch.tensor([float(first)])), a[:, 4]]))
            self._latents[index] = (z, a)
        return self._latents[index]

    def _dynamics_loss(self, z: torch.Tensor, a: torch.Tensor) -> torch.Tensor:
        """Eq. 2 on cached latent windows: f_T reads and predicts z alone (not the gripper memory)."""
        return losses.dynamics_loss(self.model.f_T, z[..., : self.model.latent_dim], a)

    def _train_skill(self, spec: SkillSpec, emit: Callable[[Event], None]) -> None:
        state = self.progress.setdefault(
            spec.name, {"trajectories": 0, "done": False, "classifier": [], "truth": [], "seconds": 0.0}
        )
        if state["done"] and not self._budget_grew(state):
            return
        state["done"] = False
        stages = skill_stages(spec, self.cfg)
        for s in stages:
            self._add_stage(s)
        self._load_examples(spec)
        self._read_labels(spec)
        if skill_config(spec, self.cfg).mpc.gripper_latch:
            self._latched.add(spec.name)
        cfg = self.cfg
        while not state["done"]:
            t0 = time.perf_counter()
            episode, believed, true = self._collect(spec, stages, state["trajectories"])
            entry = self.D.append(episode)
            if cfg.reward == "grounding":  # whether the heads read the skill done at any frame of it
                state.setdefault("heads", []).append(bool(self._effects_seen(entry.index, spec.name).any()))
            self._read_labels(spec)
            metrics = self._update_latent(cfg.J, stages, spec.name) if self.frozen else self._update(cfg.J)
            state["trajectories"] += 1
            state["classifier"].append(bool(believed))
            state["truth"].append(bool(true))
            state["seconds"] += time.perf_counter() - t0
            recent = state["classifier"][-cfg.window :]
            rate = sum(recent) / len(recent)
            state["done"] = bool(
                (
                    state["trajectories"] >= cfg.min_trajectories
                    and len(recent) >= cfg.window
                    and rate >= cfg.target_success
                )
                or state["trajectories"] >= cfg.max_trajectories
            )
            self._checkpoint()
            event = {
                "skill": spec.name,
                "trajectory": state["trajectories"],
                "classifier_rate": rate,
                "true_rate": sum(state["truth"][-cfg.window :]) / len(recent),
                "believed": bool(believed),
                "true": bool(true),
                "seconds": round(time.perf_counter() - t0, 2),
                "done": state["done"],
                **({"labelled": {k: n for k, n in self._labelled.items() if k in stages}} if cfg.label_queries else {}),
                **metrics,
            }
            self._record(event, emit)

    def _budget_grew(self, state: dict[str, Any]) -> bool:
        """A skill stopped at its budget resumes when the budget has since been raised."""
        recent = state["classifier"][-self.cfg.window :]
        reached = len(recent) >= self.cfg.window and sum(recent) / len(recent) >= self.cfg.target_success
        return not reached and state["trajectories"] < self.cfg.max_trajectories

    # -- collection -----------------------------------------------------------------------------

    def _fresh_scene(self) -> Any:
        """A world of its own for each trajectory (0.1 s to build).

        No physics state carries over from the trajectories before it (as in `eval skills`,
        where a trial's outcome then depends on its seed alone).
        """
        from sim.scene import DeskScene

        if self._scene is not None:
            self._scene.close()
        self._scene = DeskScene(cameras=self.cfg.cameras)
        return self._scene

    def _collect(
        self, spec: SkillSpec, stages: list[str], index: int, random_actions: bool = False
    ) -> tuple[Episode, bool, bool]:
        """One trajectory of H steps with MPC and exploration (or uniformly random actions).

        The policy sees pixels only.
        """
        from sim import samplers, truth
        from sim import stages as stages_sim

        scene = self._fresh_scene()
        row = spec.rows[index % len(spec.rows)]
        start = samplers.sample_skill(
            scene,
            row,
            np.random.default_rng([self.cfg.seed, index, len(self.D), *([self.cfg.draw] if self.cfg.draw else [])]),
            self.split,
            self.cfg.grasp_items or None,
        )
        at = self.cfg.reset_at(index)
        if not random_actions and self.rng.random() < at.start:
            from sim import oracle, resets

            share = 1.0 if at.path >= 1.0 else at.path + (1.0 - at.path) * float(self.rng.random())
            to_site = resets.approach(scene, spec.action, start.targets, self.rng, at.jitter_cm, at.height_cm, share)
            oracle.run(scene, to_site, 80)
            if at.solve > 0.0:  # part of the way to the goal, by the scripted solution (a reverse curriculum)
                last = spec.stages[-1].when
                resets.solve_part(scene, spec.action, start.targets, at.solve * float(self.rng.random()), last)
        cfg = skill_config(spec, self.cfg)
        if random_actions:  # the pretraining's data: no held command (a skill's gripper_keep still applies)
            cfg = cfg.model_copy(update={"epsilon": 1.0, "mpc": cfg.mpc.model_copy(update={"gripper_steps": "each"})})
        # The true atoms and the skill's stages that truly hold, per frame: stored apart, for
        # evaluation only (what the robot reached, beside what its classifiers said it reached).
        obs, acts, stage_ids, atoms = [scene.render()], [], [], []
        reached: list[list[str]] = []
        told = None
        if cfg.reward == "truth" and not random_actions:  # privileged: the diagnostic's perfect classifier

            def told() -> list[bool]:  # the frame just recorded (record_truth runs after each render)
                return [s.split("/", 1)[1] in reached[-1] for s in stages]

        grip = scene.gripper  # the robot's command as the skill begins (recorded for grip_memory)
        policy = EmberPolicy(
            self.model,
            stages or ["-"],
            cfg,
            self.space,
            seed=cfg.seed + len(self.D) + DRAW_STRIDE * cfg.draw,
            explore=True,
            grip=grip,
            told=told,
        )

        def record_truth() -> None:
            now = truth.ground_truth(scene)
            atoms.append(sorted(now))
            reached.append([s.name for s in spec.stages if stages_sim.stage_holds(scene, s.when, now)])

        record_truth()
        for _ in range(cfg.H_train):
            a = policy.random_action() if random_actions else policy.act(obs[-1])
            stage_ids.append(policy.k)
            scene.step(a)
            acts.append(a)
            obs.append(scene.render())
            record_truth()
            if policy.ended:  # mpc.release_steps after the hand let go: the episode's end, terminal in Eq. 4
                break
        if not random_actions:
            policy.observe(obs[-1])
        stage_ids.append(policy.k)
        labels = None
        if not random_actions and cfg.label_queries:
            labels = person_labels(reached, [s.name for s in spec.stages], cfg.label_queries)
        # Judged by this skill's own action's effects (its start may be another action's row).
        true = judge_skill(self.domain, spec.action, start.targets, scene)
        ep = Episode(
            spec.name,
            np.stack(obs),
            np.asarray(acts, np.float32),
            np.asarray(stage_ids, np.int16),
            atoms,
            {
                "row": row,
                "targets": list(start.targets),
                "grip": grip,
                "believed": policy.succeeded,
                "true": true,
                "stages": reached,
            },
            labels,
            terminal=policy.ended,
        )
        return ep, policy.succeeded, true

    # -- learning -------------------------------------------------------------------------------

    def _add_stage(self, stage: str) -> None:
        if stage in self.model.stages:
            return
        self.model.add_stage(stage)
        self.opt.add_param_group({"params": self._head_params(stage)})

    def _head_params(self, stage: str) -> list[torch.nn.Parameter]:
        return [p for h in (self.model.R(stage), self.model.Q(stage), self.model.V(stage)) for p in h.parameters()]

    def _load_examples(self, spec: SkillSpec) -> None:
        from sim.examples import load_examples

        for stage in spec.stages:
            key = f"{spec.name}/{stage.name}"
            folder = spec.examples_dir(stage.name)
            images = load_examples(folder, len(self.cfg.cameras)) if folder.exists() else np.zeros((0,))
            if len(images) == 0:
                raise BadInput(
                    Problem(
                        f"no example images for stage {key} in {folder}; "
                        f"render them with `ember-tamp examples --skill {spec.name}`"
                    )
                )
            self._examples[key] = torch.as_tensor(images)
            if self.frozen:
                self._z_positives[key] = self.model.encode(self._examples[key])
                self._labelled[key] = 0
        self._labels_read -= {e.index for e in self.D.entries if e.skill == spec.name}  # read again into the new pools

    def _read_labels(self, spec: SkillSpec) -> None:
        """Add the frames of this skill's trajectories that a person said hold a stage to its positives.

        Only the answers (the episode's ``labels``) are read, never its privileged record. Each
        episode is read once; a resumed run reads them all again from D. Such frames are then
        left out of that stage's negatives (``_said_holds``).
        """
        if not self.frozen:
            return
        for entry in self.D.entries:
            if entry.skill != spec.name or entry.index in self._labels_read:
                continue
            self._labels_read.add(entry.index)
            labels = self.D.steps(entry.index).get("labels")
            if labels is None:
                continue
            z = self._latent(entry.index)[0]
            for column, stage in enumerate(spec.stages):
                said = np.flatnonzero(labels[:, column] == 1)
                key = f"{spec.name}/{stage.name}"
                if len(said) and key in self._z_positives:
                    positives = self.model.classifier_input(z[said], key)  # as the examples: no gripper memory
                    self._z_positives[key] = torch.cat([self._z_positives[key], positives])
                    self._labelled[key] += len(said)
                    self._said.setdefault(key, {})[entry.index] = labels[:, column] == 1

    def _update_latent(self, steps: int, stages: list[str], skill: str) -> dict[str, float]:
        """J steps of Eq. 2 and of Eqs. 3-4 for this skill's stages, on cached latents of D.

        f_T learns on windows from all of D. The heads learn on the same windows, or with
        ``head_data: skill`` on windows of this skill's own trajectories (its random-action ones
        included). With ``skill_negatives`` > 0, that share of the classifiers' negatives are
        frames of this skill's own trajectories, the rest the heads' windows' frames. With
        ``reward_holdout`` the classifiers' negatives are windows of every other of the skill's
        trajectories (the first, the third, ...) and the Q-functions' and value heads' windows are
        drawn from the rest, so Eq. 4 reads each reward on frames its classifier never saw.
        """
        cfg = self.cfg
        L, B = cfg.mpc.L, cfg.batch_size
        usable = [e.index for e in self.D.entries if e.length >= L]
        if not usable:
            return {}
        own = [e.index for e in self.D.entries if e.skill == skill and e.length > 0]
        own_windows = (
            [e.index for e in self.D.entries if e.skill == skill and e.length >= L] if cfg.head_data == "skill" else []
        )
        no_split: tuple[list[int], list[int]] = (own_windows, [])
        q_windows, neg_windows = holdout_folds(self.D, skill, own_windows) if cfg.reward_holdout else no_split
        n_own = round(cfg.skill_negatives / (1 - cfg.skill_negatives) * B * (L + 1)) if own else 0
        totals: dict[str, float] = {}
        for _ in range(steps):
            z, a, at = self._windows_at(usable, B, L)  # (B, L + 1, z_dim), (B, L, 5)
            dyn = self._dynamics_loss(z, a)
            if own_windows:
                z, a, at = self._windows_at(q_windows, B, L)
            negatives, neg_at = None, at
            if neg_windows:
                z_n, _, neg_at = self._windows_at(neg_windows, B, L)
                negatives = z_n.reshape(-1, *z_n.shape[2:])
            frames = [(i, t + j) for i, t in neg_at for j in range(L + 1)]
            extra = None
            if n_own:
                picked = [int(i) for i in self.rng.choice(own, size=n_own)]
                at_own = [(i, int(self.rng.integers(len(self._latent(i)[0])))) for i in picked]
                extra = torch.stack([self._latent(i)[0][t] for i, t in at_own])
                frames += at_own
            said = {s: self._said_holds(s, frames) for s in stages if s in self._said}
            rewards = None
            if cfg.reward == "truth":
                rewards = {s: self._truly_holds(s, at, L) for s in stages}
            elif cfg.reward == "grounding":  # the last stage's; the earlier ones keep their classifiers
                rewards = {stages[-1]: self._heads_read(skill, at, L)}
            heads = self._head_losses(
                stages, z, a, lambda s: self._pick(self._z_positives[s]), extra, said, rewards, negatives,
                self._terminal(at, L),
            )  # fmt: skip
            self._step({"dynamics": dyn, **heads}, totals, steps)
        return {k: round(v, 4) for k, v in totals.items()}

    def _terminal(self, windows: list[tuple[int, int]], L: int) -> torch.Tensor | None:
        """1 at frames t + 1 .. t + L of each (episode, t) window that end an episode for good, else 0.

        An episode ends for good when its skill stopped ``mpc.release_steps`` after letting go
        (``terminal`` in its steps, recorded as it was collected); None when no window holds such an end.
        """
        steps = [self.D.steps(i) for i, _ in windows]  # read once per episode, then kept
        ends = [len(s["actions"]) if bool(s.get("terminal", False)) else -1 for s in steps]
        if max(ends, default=-1) < 0:
            return None
        return torch.tensor(
            [float(t + u == end) for (_, t), end in zip(windows, ends, strict=True) for u in range(1, L + 1)]
        )

    def _truly_holds(self, stage: str, windows: list[tuple[int, int]], L: int) -> torch.Tensor:
        """``reward: truth``: 1 where ``stage`` truly holds at frames t + 1 .. t + L of each (episode, t) window.

        Read from D's privileged record of the skill's own trajectories (the diagnostic's perfect
        classifier), in the order of ``z[:, 1:]`` flattened.
        """
        name = stage.split("/", 1)[1]
        for i, _ in windows:
            if i not in self._reached:  # one read of the episode's record, for all its stages
                self._reached[i] = self.D.record(i)["info"]["stages"]
        held = [name in self._reached[i][u] for i, t in windows for u in range(t + 1, t + L + 1)]
        return torch.tensor(held, dtype=torch.float32)

    def _heads_read(self, skill: str, windows: list[tuple[int, int]], L: int) -> torch.Tensor:
        """``reward: grounding``: 1 where the heads read ``skill``'s effects at frames t + 1 .. t + L of each window.

        In the order of ``z[:, 1:]`` flattened, as ``_truly_holds``.
        """
        held = [bool(self._effects_seen(i, skill)[u]) for i, t in windows for u in range(t + 1, t + L + 1)]
        return torch.tensor(held, dtype=torch.float32)

    def _effects_seen(self, index: int, skill: str) -> np.ndarray:
        """Per frame of episode ``index`` of ``skill``, whether the grounding heads read its action's effects.

        The effects are those the heads have an output for (``registry.effect_literals``), each at
        p > 0.5 (``heads.literals_held``); read once per episode, on its pixels, as the skill saw them.
        """
        if index not in self._seen:
            heads, literals = self._heads_for(skill)
            from ember_tamp.grounding.heads import literals_held

            self._seen[index] = literals_held(heads, literals, self.D.obs(index))
        return self._seen[index]

    def _heads_for(self, skill: str) -> tuple[Any, list[str]]:
        """``reward: grounding``'s heads (loaded once) and the literals of ``skill``'s effects they read.

        BadInput (exit 2) for a heads file that is missing, sees other cameras, or reads none of them.
        """
        from ember_tamp import paths
        from ember_tamp.grounding import heads as heads_module
        from ember_tamp.grounding.registry import effect_literals, load_registry

        path = paths.resolve(Path(self.cfg.reward_heads))
        if self._reward_heads is None:
            self._reward_heads = (heads_module.load(path, tuple(self.cfg.cameras), []), {})
        heads, literals = self._reward_heads
        if skill not in literals:
            schema = self.domain.actions[self.skills[skill].action]
            literals[skill] = effect_literals(schema, [b for b in load_registry() if b.atom in heads.atoms])
            if not literals[skill]:
                raise BadInput(
                    Problem(f"reward: grounding: the heads read none of {schema.name}'s effects (they read "
                            f"{', '.join(heads.atoms)})", path)
                )  # fmt: skip
        return heads, literals[skill]

    def _said_holds(self, stage: str, frames: list[tuple[int, int]]) -> torch.Tensor:
        """Which of these (episode, frame) a person said hold ``stage``: its positives, so not its negatives."""
        said = self._said[stage]
        return torch.tensor([bool(said[i][t]) if i in said else False for i, t in frames])

    def _windows(self, episodes: list[int], B: int, L: int) -> tuple[torch.Tensor, torch.Tensor]:
        """B random L-step windows of cached latents (B, L + 1, z_dim) and actions (B, L, 5) from ``episodes``."""
        z, a, _ = self._windows_at(episodes, B, L)
        return z, a

    def _windows_at(
        self, episodes: list[int], B: int, L: int
    ) -> tuple[torch.Tensor, torch.Tensor, list[tuple[int, int]]]:
        """``_windows``, with the (episode, first step) of each window."""
        zs, acts, at = [], [], []
        for i in self.rng.choice(episodes, size=B):
            z_ep, a_ep = self._latent(int(i))
            t = int(self.rng.integers(len(a_ep) - L + 1))
            zs.append(z_ep[t : t + L + 1])
            acts.append(a_ep[t : t + L])
            at.append((int(i), t))
        return torch.stack(zs), torch.stack(acts), at

    def _pick(self, pool: torch.Tensor) -> torch.Tensor:
        """A minibatch of batch_size rows of ``pool``, drawn with replacement."""
        return pool[torch.randint(len(pool), (self.cfg.batch_size,), generator=self.generator)]

    def _head_losses(
        self,
        stages: list[str],
        z: torch.Tensor,
        a: torch.Tensor,
        positives: Callable[[str], torch.Tensor],
        extra_negatives: torch.Tensor | None = None,
        said: dict[str, torch.Tensor] | None = None,
        rewards: dict[str, torch.Tensor] | None = None,
        negatives: torch.Tensor | None = None,
        done: torch.Tensor | None = None,
    ) -> dict[str, torch.Tensor]:
        """Eqs. 3-4 and the value head for ``stages`` on windows z (B, L + 1, ...) and actions (B, L, 5).

        Negatives are every frame of the windows, or ``negatives`` where given (and
        ``extra_negatives``, if given), less, per stage, those ``said[stage]`` marks (frames a
        person said hold it, in the same order);
        ``rewards[stage]``, where given, is Eq. 4's reward at z[:, 1:] in place of the classifier's;
        ``positives(stage)`` gives a minibatch of that stage's examples, in the heads' input
        space; ``done`` (as z[:, 1:] flattened, or None) marks the frames that end their episode
        for good (``_terminal``). Pixel heads (ember-no-vae) have no value head.
        """
        cfg, model = self.cfg, self.model
        feat = z.shape[2:]
        z_neg = z.reshape(-1, *feat) if negatives is None else negatives
        if extra_negatives is not None:
            z_neg = torch.cat([z_neg, extra_negatives])
        z_t, z_next, a_t = z[:, :-1].reshape(-1, *feat), z[:, 1:].reshape(-1, *feat), a.reshape(-1, 5)
        cls = q = v = torch.zeros(())
        for s in stages:
            prior = cfg.classifier_priors.get(s, 0.0)
            neg = z_neg if said is None or s not in said else z_neg[~said[s]]
            z_pos = self._noisy(positives(s))
            cls = cls + losses.classifier_loss(
                model, s, z_pos, self._noisy(neg), prior, cfg.classifier_mixup, self.generator
            )
            r = rewards.get(s) if rewards is not None else None
            latch = cfg.grip_memory and skill_of(s) in self._latched  # the latents carry the memory
            y = losses.q_target(
                model, s, z_next, self.space, cfg.q_actions, cfg.gamma, self.generator, r,
                n_step=cfg.n_step, window=a.shape[1], latch=latch, done=done,
            )  # fmt: skip
            q = q + losses.q_loss(model, s, z_t, a_t, y)
            if not model.pixels:
                target_v = losses.value_target(model, s, z_t, self.space, cfg.q_actions, self.generator, latch)
                v = v + torch.nn.functional.mse_loss(model.V(s)(z_t), target_v)
        return {"classifier": cls, "q": q, "value": v}

    def _noisy(self, z: torch.Tensor) -> torch.Tensor:
        """Latents with Eq. 3's training noise (``classifier_noise``); pixels are left as they are."""
        if self.cfg.classifier_noise == 0 or self.model.pixels:
            return z
        return z + self.cfg.classifier_noise * torch.randn(z.shape, generator=self.generator)

    def _step(self, terms: dict[str, torch.Tensor], totals: dict[str, float], steps: int) -> None:
        """One optimiser step on the sum of ``terms``; their running means go into ``totals``."""
        loss = sum(terms.values(), torch.zeros(()))
        self.opt.zero_grad(set_to_none=True)
        loss.backward()
        self.opt.step()
        self.model.update_targets(self.cfg.tau)
        for k, val in terms.items():
            totals[k] = totals.get(k, 0.0) + float(val.detach()) / steps

    def _update(self, steps: int) -> dict[str, float]:
        """J gradient steps of Eqs. 1-4 on minibatches of L-step windows from D."""
        cfg, model = self.cfg, self.model
        L, B = cfg.mpc.L, cfg.batch_size
        if not any(e.length >= L for e in self.D.entries):
            return {}
        totals: dict[str, float] = {}
        stages = [s for s in model.stages if s in self._examples]
        for _ in range(steps):
            obs, acts = self.D.sample_windows(B, L, self.rng)
            obs_t = torch.as_tensor(obs)
            a = self.space.normalize(torch.as_tensor(acts))
            if model.pixels:  # ember-no-vae: no VAE, no f_T; the heads see the pixels
                shared = {"vae": torch.zeros(()), "dynamics": torch.zeros(())}
                z = windows_to_input(obs_t)
            else:
                vd = losses.vae_dynamics_loss(model, obs_t, a, cfg.beta, cfg.recon_foreground)
                shared = {"vae": vd["vae"], "dynamics": vd["dynamics"]}
                z = vd["mu"]  # (B, L + 1, z_dim), detached: the heads learn on the latent, not into it
            heads = self._head_losses(stages, z, a, lambda s: model.encode(self._pick(self._examples[s])))
            self._step({**shared, **heads}, totals, steps)
        return {k: round(v, 4) for k, v in totals.items()}

    def _checkpoint(self) -> None:
        checkpoint.save(
            self.model,
            self.weights,
            self.domain.sha256,
            {
                "skills": {
                    k: {"trajectories": v["trajectories"], "done": v["done"]}
                    for k, v in self.progress.items()
                    if not k.startswith("_")
                }
            },
        )
        checkpoint.save_optimizer(self.opt, self.run / "optimizer.pt")
        streams = {"numpy": self.rng.bit_generator.state, "torch": self.generator.get_state()}
        write_via(self.run / RNG_FILE, lambda tmp: torch.save({**streams, "global": torch.get_rng_state()}, tmp))
        _write_json(self.run / "progress.json", self.progress)

    def _restore_rng(self, saved: dict[str, Any]) -> None:
        """The random streams as the last checkpoint left them, so a resumed run goes on as an unbroken one."""
        self.rng.bit_generator.state = saved["numpy"]
        self.generator.set_state(saved["torch"])
        torch.set_rng_state(saved["global"])

    def close(self) -> None:
        if self._scene is not None:
            self._scene.close()
