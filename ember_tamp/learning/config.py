"""Hyper-parameters of the EMBER learner. Defaults are the paper's where it gives them.

The paper's Table of hyper-parameters: H = 50 (training episodes), H = 100 (test), m0 = 150,
m1 = 200, gamma = 0.98, L = 5, four cameras; the classifiers and Q-functions are five-layer
networks. The rest (latent size, widths, learning rate, batch size, J, exploration) are not
given in the paper and are ours; each says so.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Literal, NamedTuple, get_origin

from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

from ember_tamp.errors import BadInput, Problem, closest

METHODS = ("ember", "ember-no-dynamics", "ember-no-vae", "bee", "ember-skill-reward")


class MPCConfig(BaseModel):
    """Eq. 5: m0 sequences of L actions rolled through f_T, each scored by max over m1 of f_Q."""

    model_config = ConfigDict(frozen=True, extra="forbid")
    m0: int = Field(150, ge=1, description="paper: 150 action sequences")
    m1: int = Field(200, ge=1, description="paper: 200 sampled actions in the Q maximisation")
    L: int = Field(5, ge=1, description="paper: rollout horizon 5")
    fast: bool = Field(
        False, description="score sequences with the distilled value head V^k instead of max over m1 of Q^k"
    )
    gripper: Literal["sequence", "q", "split"] = Field(
        "sequence",
        description="the executed gripper command: the best sequence's own (Eq. 5); the one of {open, close} "
        "that the stage's Q-function prefers at z_t for the best sequence's first motion; or, with gripper_latch, "
        "'split': open now when the best candidate that lets go within its horizon outscores the best that holds, "
        "else the command last executed, so a release the search keeps putting off is taken (ours; docs/learning.md)",
    )
    gripper_steps: Literal["each", "one"] = Field(
        "each",
        description="a candidate sequence's gripper commands: drawn for each of its L steps (the paper's uniform "
        "samples), or one drawn and held for all L, so that Eq. 5 scores what keeping the fingers shut or open "
        "for L steps predicts; with 'one' the exploration's random actions keep the gripper command last "
        "executed, so only MPC changes it (ours; docs/learning.md)",
    )
    gripper_keep: float = Field(
        0.0,
        ge=0.0,
        le=1.0,
        description="each sampled action's gripper command repeats the one before it (the executed action's, for "
        "a sequence's first) with this probability, else is drawn uniformly from {open, close}; also the "
        "exploration's random actions (ours; 0: the paper's uniform samples; docs/learning.md)",
    )
    gripper_latch: bool = Field(
        False,
        description="a release skill lets go once: once the skill's executed gripper command is open, every later "
        "command is open (the exploration's random actions, Eq. 5's candidates, within a candidate from its first "
        "open step, Q's sampled actions where a latent's gripper memory is open, the executed command), so with "
        "grip_memory a shut memory means the item is still held (ours; docs/learning.md)",
    )
    release_steps: int = Field(
        0,
        ge=0,
        description="with gripper_latch, the skill ends this many steps after the step that let go (in training, "
        "in `eval skills` and in the executive), and in frozen-latent training that end is terminal in Eq. 4: the "
        "item has settled, in place or not, and nothing after can change it (ours; 0: it runs on; docs/learning.md)",
    )
    motion_hold: float = Field(
        0.0,
        ge=0.0,
        le=1.0,
        description="the share of the m0 candidate sequences whose motion (translation, wrist rotation) repeats "
        "their first step's over all L steps, straight lines, the rest drawn step by step; the gripper commands "
        "as sampled (ours, after iCEM's temporally correlated samples; 0: the paper's uniform sequences; "
        "docs/learning.md)",
    )
    wrist: Literal["free", "fixed"] = Field(
        "free",
        description="'fixed': no sampled action (Eq. 5's candidates, Q's maximisation, exploration) turns the wrist, "
        "so the hand keeps the yaw it starts with, a skill's own action space smaller than the robot's (ours; "
        "'free': the paper's five-dimensional action; docs/learning.md)",
    )
    stop_frames: int = Field(
        1,
        ge=1,
        description="a skill is done when its last stage's classifier has fired on this many consecutive frames "
        "(paper: 1, Algorithm 2's f_R^k > 0.5 on one frame; ours; docs/learning.md)",
    )
    stop_by: Literal["classifier", "grounding"] = Field(
        "classifier",
        description="what tells a skill it is done: its last stage's classifier (Algorithm 2), or the grounding the "
        "planner reads (the grounding heads, domain/grounding.yaml) seeing its action's effects, where a run has "
        "that grounding loaded (eval skills, the executive; training's belief is always the classifier's); "
        "stop_frames counts either (ours; docs/learning.md)",
    )
    stop_in_order: bool = Field(
        False,
        description="count those frames only once the stages' classifiers have led the skill to its last stage "
        "(ours; paper: the last stage's classifier whatever stage the skill is in; docs/learning.md)",
    )
    advance_frames: int = Field(
        1,
        ge=1,
        description="a skill moves on from a stage when that stage's classifier has fired on this many consecutive "
        "frames (1: on the first, as the paper's stages; ours; docs/learning.md)",
    )
    stage_rule: Literal["advance", "recheck", "furthest"] = Field(
        "advance",
        description="how the skill's stage follows its classifiers: 'advance', on to the next stage once the "
        "current stage's classifier fires (after advance_frames), never back; 'recheck', every frame the first "
        "stage whose classifier does not fire, so a stage whose condition is lost is worked on again and a "
        "classifier's one-frame misfire moves the skill on for that frame only; 'furthest', every frame the stage "
        "after the furthest one whose classifier fires (the first stage if none does), for stages that follow one "
        "another rather than add up, as the hand at the handle and then the handle held (ours; docs/learning.md)",
    )

    skip_stages: tuple[str, ...] = Field(
        (),
        description="stages, by name, the skill does not work through: their classifiers do not move it and their "
        "Q-functions do not act, as if the skill had the other stages alone; their heads are still trained, and the "
        "last stage cannot be skipped. On a command line, names joined by '+' (ours; docs/learning.md)",
    )

    @field_validator("skip_stages", mode="before")
    @classmethod
    def _names(cls, value: Any) -> Any:
        return tuple(n.strip() for n in value.split("+") if n.strip()) if isinstance(value, str) else value

    @model_validator(mode="after")
    def _one_way_to_move_on(self) -> MPCConfig:
        if self.stage_rule != "advance" and self.advance_frames > 1:
            raise ValueError(
                f"advance_frames counts frames before moving on for good; stage_rule {self.stage_rule!r} never does"
            )
        if self.release_steps and not self.gripper_latch:
            raise ValueError("release_steps counts the steps after the hand let go for good: it needs gripper_latch")
        if self.gripper == "split" and not self.gripper_latch:
            raise ValueError("gripper 'split' weighs letting go for good against holding: it needs gripper_latch")
        return self


#: The paper's search (Eq. 5 with its Table of hyper-parameters, MPCConfig's defaults): ``mpc_option``'s ``paper``.
PAPER_SEARCH: dict[str, Any] = {name: MPCConfig.model_fields[name].default for name in ("fast", "m0", "m1", "L")}
MPC_MODES = ("paper", "fast")


def mpc_option(text: str, option: str = "--mpc") -> dict[str, Any]:
    """``MPCConfig`` settings from a command line: a mode and ``name=value`` settings, comma-separated.

    ``paper`` is the paper's search (``PAPER_SEARCH``: max over m1 = 200 actions of Q for each of
    m0 = 150 sequences of L = 5 steps), ``fast`` the value head in its place (the rest as the
    weights and the skills' YAML set it); ``L=2``, ``m0=300`` and the like set one setting each,
    later parts over earlier ones (``paper,L=2``). The settings override every skill's own.
    BadInput, naming ``option``, for an unknown mode or setting or a value ``MPCConfig`` refuses.
    """
    update: dict[str, Any] = {}
    fields = list(MPCConfig.model_fields)
    for part in (p.strip() for p in text.split(",")):
        name, is_setting, value = part.partition("=")
        name = name.strip()
        if is_setting:
            if name not in fields:
                raise BadInput(
                    Problem(
                        f"{option}: unknown MPC setting {name!r} in {text!r}; settings are {', '.join(fields)}",
                        hint=next((f for f in fields if f.lower() == name.lower()), None) or closest(name, fields),
                    )
                )
            update[name] = value.strip()
        elif part in MPC_MODES:
            update |= PAPER_SEARCH if part == "paper" else {"fast": True}
        else:
            raise BadInput(
                Problem(
                    f"{option}: unknown MPC mode {part!r} in {text!r}; modes are paper, fast, and name=value "
                    "settings (L=2, m0=300)",
                    hint=closest(part, MPC_MODES),
                )
            )
    try:  # pydantic parses the values ("2" an int, "true" a bool) and checks their bounds
        parsed = MPCConfig.model_validate(update)
    except ValidationError as e:
        raise refused(e, update, option, f" (in {text!r})") from None
    return {name: getattr(parsed, name) for name in update}


def refused(e: ValidationError, update: dict[str, Any], option: str, context: str = "") -> BadInput:
    """A command line's settings that a configuration refused, as BadInput naming the option and the setting.

    The first of pydantic's errors, with the value given for it; none is named where settings
    conflict (a model-level check: pydantic's location is empty).
    """
    first = e.errors()[0]
    where = ".".join(str(x) for x in first["loc"])
    said = f"{where}={update.get(where)!r}: " if where in update else ""
    return BadInput(Problem(f"{option}: {said}{first['msg']}{context}"))


#: ``stop_rule``'s hint for an unknown part: the part it starts like.
STOP_HINTS = (("in", "in-order"), ("n", "n=3"), ("g", "grounding"))


def stop_rule(text: str, option: str = "--stop") -> dict[str, Any]:
    """A stop rule's ``MPCConfig`` settings from its name: paper, or parts joined by commas.

    The parts: ``n=K`` (on K consecutive frames), ``in-order`` (once the stages have led the skill
    to its last) and ``grounding`` (the planner's grounding reading the action's effects, not the
    last stage's classifier). ``paper`` is Algorithm 2's rule. BadInput, naming ``option`` (where
    the name was given), for any other name.
    """
    rule: dict[str, Any] = {"stop_frames": 1, "stop_in_order": False, "stop_by": "classifier"}
    if text.strip() == "paper":
        return rule
    for part in (p.strip() for p in text.split(",")):
        if part == "in-order":
            rule["stop_in_order"] = True
        elif part == "grounding":
            rule["stop_by"] = "grounding"
        elif part.startswith("n=") and part[2:].isdigit() and int(part[2:]) >= 1:
            rule["stop_frames"] = int(part[2:])
        else:
            raise BadInput(
                Problem(
                    f"{option}: unknown stop rule {part!r} in {text!r}; expected paper, or any of n=K (K >= 1), "
                    "in-order and grounding joined by commas",
                    hint=next((name for start, name in STOP_HINTS if part.startswith(start)), "paper"),
                )
            )
    return rule


def stop_rule_name(stop_frames: int, stop_in_order: bool, stop_by: str = "classifier") -> str:
    """``stop_rule``'s inverse: paper, or its parts (grounding, in-order, n=K) joined by commas."""
    parts = (["grounding"] if stop_by == "grounding" else []) + (["in-order"] if stop_in_order else [])
    parts += [f"n={stop_frames}"] if stop_frames > 1 else []
    return ",".join(parts) or "paper"


def _is_scalar(annotation: Any) -> bool:
    """Whether a configuration field holds one value a command line can give (a number, a flag, a name)."""
    return annotation in (int, float, bool, str) or get_origin(annotation) is Literal


class Start(NamedTuple):
    """Where one training trajectory starts (``LearnerConfig.reset_at``): the reset's settings in effect."""

    start: float  # the chance it starts at the skill's site (reset_start)
    jitter_cm: float
    height_cm: float
    path: float
    solve: float


class ResetLevel(BaseModel):
    """One step of ``reset_schedule``: from a skill's ``after``-th training trajectory on, its starts."""

    model_config = ConfigDict(frozen=True, extra="forbid")
    after: int = Field(ge=0, description="the skill's training trajectories before this level takes over")
    start: float = Field(ge=0.0, le=1.0, description="as reset_start")
    jitter_cm: float = Field(ge=0.0, description="as reset_jitter_cm")
    height_cm: float = Field(ge=0.0, description="as reset_height_cm")
    path: float = Field(1.0, ge=0.0, le=1.0, description="as reset_path")
    solve: float = Field(0.0, ge=0.0, lt=1.0, description="as reset_solve")


class LearnerConfig(BaseModel):
    """Everything Algorithm 1 needs; ``ember-tamp train --config PATH`` reads it from YAML."""

    model_config = ConfigDict(frozen=True, extra="forbid")
    method: str = Field("ember", description=f"one of {', '.join(METHODS)}")
    cameras: tuple[str, ...] = ("wrist", "left-shoulder", "right-shoulder", "left-waist")
    image_size: int = 64
    # Networks (ours: the paper uses a greedy hierarchical VAE; see docs/learning.md).
    encoder: Literal["stacked", "per-camera"] = Field(
        "stacked",
        description="f_enc reads the cameras stacked as one image's channels, or each camera through one shared "
        "trunk, their features concatenated (ours; docs/learning.md)",
    )
    z_dim: int = 64
    channels: tuple[int, ...] = (32, 64, 128, 256)
    hidden: int = 256
    head_layers: int = Field(5, description="paper: five-layer classifiers and Q-functions")
    beta: float = Field(1.0, description="weight of the KL term of Eq. 1")
    recon_foreground: float = Field(
        0.0,
        ge=0.0,
        description="extra weight of moving pixels' error in Eq. 1 (ours; losses.vae_loss; 0: the paper's Eq. 1)",
    )
    cue: Literal["none", "rare-colour"] = Field(
        "none",
        description="features appended to z for f_T and the heads: 'rare-colour', where each camera's rarely seen "
        "colours are among its moving pixels (models.ColourCue; ours, the eighteenth session; docs/learning.md)",
    )
    grip_memory: bool = Field(
        False,
        description="the Q-functions and value heads read z and the gripper command last executed (the robot's "
        "own, not an observation); f_T and the classifiers read z alone (ours; docs/learning.md)",
    )
    # Reinforcement learning.
    gamma: float = Field(0.98, description="paper: 0.98")
    H_train: int = Field(50, description="paper: 50-step training episodes")
    H_test: int = Field(100, description="paper: 100 steps per skill at test time")
    mpc: MPCConfig = MPCConfig()
    # Optimisation (ours).
    lr: float = 3e-4
    batch_size: int = 32
    J: int = Field(40, description="gradient steps after each collected trajectory")
    tau: float = Field(0.01, description="Polyak rate of the Q target networks")
    # Exploration during training (ours).
    epsilon: float = Field(0.3, description="probability of a uniformly random action")
    noise_cm: float = Field(0.5, description="Gaussian noise on MPC's translations, cm")
    reset_start: float = Field(
        0.0,
        ge=0.0,
        le=1.0,
        description="probability that a training trajectory starts where the paper's reset motion leaves the arm "
        "(at the skill's site, sim/resets.py approach) instead of at home",
    )
    reset_jitter_cm: float = Field(
        4.0,
        ge=0.0,
        description="how far from the site, horizontally (uniform, ±cm), such a start leaves the arm",
    )
    reset_height_cm: float = Field(
        8.0,
        ge=0.0,
        description="how high above the item's centre a grasp's such start leaves the open hand, cm",
    )
    reset_path: float = Field(
        1.0,
        ge=0.0,
        le=1.0,
        description="such a start stops the reset's approach after a uniformly drawn share of its path from home, "
        "between this and 1 (1: always at the site; ours, the twenty-first session)",
    )
    reset_solve: float = Field(
        0.0,
        ge=0.0,
        lt=1.0,
        description="such a start then runs the skill's scripted solution (sim/oracle.py) for a uniformly drawn "
        "share, between 0 and this, of the steps it takes to the skill's last stage; none of its actions enter D "
        "(0: none; a reverse curriculum from the goal; ours, the twenty-third session)",
    )
    reset_schedule: tuple[ResetLevel, ...] = Field(
        (),
        description="a reverse curriculum by trajectory count: from each level's `after`-th trajectory of a skill "
        "on, its start, jitter_cm, height_cm, path and solve replace reset_start, reset_jitter_cm, "
        "reset_height_cm, reset_path and reset_solve (ours, the twentieth session; docs/learning.md)",
    )
    grasp_items: int = Field(
        0,
        ge=0,
        description="training starts of the grasp skills put up to this many objects at the site, as many as fit "
        "(the paper's reset: 'a clutter of many training objects'; 0: the row's one or three)",
    )
    skill_negatives: float = Field(
        0.0,
        ge=0.0,
        lt=1.0,
        description="share of each stage's Eq. 3 negatives drawn from the frames of that skill's own "
        "trajectories in D rather than from all of D (ours; frozen-latent only; docs/learning.md)",
    )
    head_data: Literal["all", "skill"] = Field(
        "all",
        description="the windows a skill's classifiers, Q-functions and value heads learn on: all of D, or "
        "only that skill's own trajectories ('skill', as the paper says its heads are trained; f_T always "
        "learns on all of D; frozen-latent only; docs/learning.md)",
    )
    classifier_noise: float = Field(
        0.0,
        ge=0.0,
        description="std of Gaussian noise added to both sides' latents in Eq. 3 while training (ours; "
        "0 = none; docs/learning.md)",
    )
    classifier_mixup: float = Field(
        0.0,
        ge=0.0,
        description="Beta(alpha, alpha) of mixup in Eq. 3: each input blended with one of the other side's, its "
        "target blended alike (ours, after VICE's reference classifier; 0 = the paper's Eq. 3; not with "
        "classifier_priors; docs/learning.md)",
    )
    reward_holdout: bool = Field(
        False,
        description="the classifiers learn Eq. 3 against every other of the skill's own trajectories only, and "
        "Eq. 4 reads their reward on the others (cross-fitting: the reward is read on frames its classifier never "
        "trained against; ours; needs head_data: skill; docs/learning.md)",
    )
    classifier_priors: dict[str, float] = Field(
        default_factory=dict,
        description="per stage '<skill>/<stage>': roughly the share of the robot's frames in which the stage "
        "holds; Eq. 3 then reads D as unlabelled rather than negative (nnPU; ours; docs/learning.md). "
        "A stage not named keeps the paper's Eq. 3",
    )
    label_queries: int = Field(
        0,
        ge=0,
        description="after each skill-phase trajectory a person is shown this many of its frames (evenly spaced, "
        "the last among them) and says which of the skill's stages hold; frames said to hold a stage join its "
        "Eq. 3 positives beside the example images (ours, after VICE-RAQ, Singh et al. 2019; 0: the paper's Eq. 3; "
        "frozen-latent only; docs/learning.md)",
    )
    q_actions: int = Field(32, ge=1, description="actions sampled for max_a' in the training targets of Eq. 4 (ours)")
    n_step: int = Field(
        1,
        ge=1,
        description="Eq. 4's targets back each stage's reward up over this many of a window's steps at once "
        "(n-step returns; ours; 1 = the paper's one-step target; at most mpc.L; docs/learning.md)",
    )
    reward: Literal["classifier", "truth", "grounding"] = Field(
        "classifier",
        description="Eq. 4's reward and the stages a trajectory is in while collecting: the stages' classifiers "
        "(the paper), or 'truth', the simulator's check of each stage's conditions, a perfect success classifier "
        "(privileged: a diagnostic of what the classifiers cost, never shipped), or 'grounding': the last "
        "stage's reward is 1 where the grounding heads (reward_heads) read the skill's action's effects on the "
        "frame, the earlier stages' and the collecting policy's stages stay the classifiers' (ours; pixels "
        "only). Either but the classifiers': frozen-latent with head_data: skill only; docs/learning.md",
    )
    reward_heads: str = Field(
        "weights/grounding.safetensors",
        description="reward: grounding's heads (`ember-tamp train-grounding`); a relative path is read from the "
        "working directory, else from the repository root, as every path the CLI takes",
    )
    # The shared model's schedule (ours; docs/learning.md): "joint" trains the VAE and f_T with
    # every update, as the paper does; "frozen-latent" first collects random-action trajectories
    # for every skill, trains the VAE and f_T on them, then freezes the encoder, caches every
    # frame's latent and trains f_T and the heads on latents only (CPU-affordable).
    schedule: Literal["joint", "frozen-latent"] = "joint"
    pretrain_trajectories: int = Field(0, ge=0, description="frozen-latent: random-action trajectories per skill")
    pretrain_updates: int = Field(0, ge=0, description="frozen-latent: VAE and f_T updates before the skills")
    pretrain_batch: int = Field(16, ge=1, description="frozen-latent: windows per VAE update")
    # Stopping (Algorithm 1).
    target_success: float = Field(0.9, description="stop a skill when its classifier says this rate is reached")
    window: int = Field(10, description="trajectories over which that rate is measured")
    min_trajectories: int = 10
    max_trajectories: int = Field(300, description="issue 7's budget per skill")
    dataset_updates: int = Field(
        0,
        ge=0,
        description="`train --dataset`: gradient steps per skill for a comparison method's own heads, fitted on "
        "the dataset D another run collected (ours; ember-no-vae; docs/learning.md)",
    )
    dataset_vae_updates: int = Field(
        0,
        ge=0,
        description="`train --dataset` with method ember: updates of Eq. 1 refitting the source run's VAE on frames "
        "of all of its D before the heads are fitted (ours; docs/learning.md)",
    )
    dataset_vae_batch: int = Field(64, ge=1, description="`train --dataset`: frames per VAE refit update")
    seed: int = 0
    draw: int = Field(
        0,
        ge=0,
        description="another independent draw of the run's randomness (starts, exploration, minibatches, the heads' "
        "initial weights) under the same seed; 0 is the draw every run had before it existed. A run started "
        "--pretrained-from another keeps that run's pretraining, so there it redraws the skill phase alone (ours)",
    )

    def reset_at(self, trajectory: int) -> Start:
        """The reset settings of a skill's ``trajectory``-th training start (``reset_schedule``'s level then)."""
        level = Start(self.reset_start, self.reset_jitter_cm, self.reset_height_cm, self.reset_path, self.reset_solve)
        for step in self.reset_schedule:
            if trajectory >= step.after:
                level = Start(step.start, step.jitter_cm, step.height_cm, step.path, step.solve)
        return level

    @classmethod
    def load(cls, path: Path | None) -> LearnerConfig:
        """Defaults, overridden by a YAML file if given; BadInput names what is wrong in it."""
        if path is None:
            return cls()
        from ember_tamp.yamlmodel import load_model

        return load_model(cls, path, "no such configuration file", "expected a mapping of LearnerConfig fields")

    def with_settings(self, texts: list[str], option: str = "--set") -> LearnerConfig:
        """The configuration with ``name=value`` settings of a command line over it (``train --set``).

        Each text holds one or more, comma-separated (``draw=1,max_trajectories=300``); later ones
        win. Only single-valued top-level settings: one inside another (``mpc.L``) or a list
        (``cameras``, ``reset_schedule``) is set in the YAML. The result is checked as a whole, as
        a YAML file is. BadInput, naming ``option``, for an unknown or nested setting or a value
        the configuration refuses.
        """
        fields = type(self).model_fields
        nested = {n for n, f in fields.items() if not _is_scalar(f.annotation)}
        known = [n for n in fields if n not in nested]
        update: dict[str, str] = {}
        for text in texts:
            for part in (p.strip() for p in text.split(",") if p.strip()):
                name, is_setting, value = (s.strip() for s in part.partition("="))
                if not is_setting:
                    raise BadInput(
                        Problem(f"{option}: expected NAME=VALUE, got {part!r} (draw=1, max_trajectories=300)")
                    )
                group = name.partition(".")[0]
                if group in nested:
                    raise BadInput(
                        Problem(f"{option}: {group!r} is a group of settings or a list: set {name!r} in the YAML")
                    )
                if name not in known:
                    raise BadInput(
                        Problem(
                            f"{option}: {name!r} is not a setting; settings are {', '.join(known)}",
                            hint=closest(name, known),
                        )
                    )
                update[name] = value
        if not update:
            return self
        try:  # pydantic parses each value ("1" an int, "true" a bool) and checks the whole, as for a YAML file
            return type(self).model_validate({**self.model_dump(), **update})
        except ValidationError as e:
            raise refused(e, update, option) from None

    def model_post_init(self, _: object) -> None:
        for stage, prior in self.classifier_priors.items():
            if not 0.0 <= prior < 1.0:
                raise ValueError(f"classifier_priors[{stage!r}] = {prior}: a share of D, from 0 up to (not) 1")
        if self.skill_negatives > 0 and self.schedule != "frozen-latent":
            raise ValueError("skill_negatives needs schedule: frozen-latent (the joint schedule draws all of D)")
        if self.cue != "none" and self.schedule != "frozen-latent":
            raise ValueError("cue needs schedule: frozen-latent (it is fitted on the pretraining's random-action data)")
        if self.label_queries and self.schedule != "frozen-latent":
            raise ValueError("label_queries needs schedule: frozen-latent (the labelled frames' latents are cached)")
        if self.head_data != "all" and self.schedule != "frozen-latent":
            raise ValueError("head_data: skill needs schedule: frozen-latent (the joint schedule draws all of D)")
        if self.classifier_mixup and self.classifier_priors:
            raise ValueError("classifier_mixup and classifier_priors cannot be combined: mixup blends the plain Eq. 3")
        if self.reward_holdout and (self.head_data != "skill" or self.label_queries or self.skill_negatives):
            raise ValueError(
                "reward_holdout needs head_data: skill, and neither label_queries nor skill_negatives "
                "(it splits the skill's own trajectories between the classifiers and the Q-functions)"
            )
        if self.grip_memory and (self.method == "ember-no-vae" or self.schedule != "frozen-latent"):
            raise ValueError(
                "grip_memory needs schedule: frozen-latent (the commands join the cached latents) and the latent "
                "heads (ember-no-vae's read pixels)"
            )
        if self.n_step > self.mpc.L:
            raise ValueError(f"n_step {self.n_step} exceeds mpc.L {self.mpc.L}: the returns run within one window")
        if self.reward == "truth" and self.head_data != "skill":
            raise ValueError("reward: truth needs head_data: skill (D records the truth of a skill's own stages only)")
        if self.reward == "grounding" and self.head_data != "skill":
            raise ValueError("reward: grounding needs head_data: skill (the heads read the skill's own trajectories)")
        afters = [level.after for level in self.reset_schedule]
        if afters != sorted(set(afters)):
            raise ValueError(f"reset_schedule: each level's `after` must exceed the one before it, got {afters}")
        if self.method not in METHODS:
            from ember_tamp.errors import closest

            hint = closest(self.method, METHODS)
            raise ValueError(
                f"unknown method {self.method!r}; methods are {', '.join(METHODS)}"
                + (f" (did you mean {hint!r}?)" if hint else "")
            )
