"""Weights in safetensors with JSON metadata, written atomically and checked on load.

The metadata says what the weights are (``ember-tamp learner``), the domain they bind to (the
SHA-256 of domain/ember.pddl), the input (cameras and image size), the stages they have heads
for, and the configuration that trained them. Loading refuses a mismatch and names it.
"""

from __future__ import annotations

import copy
import json
from pathlib import Path
from typing import Any

import torch
from safetensors.torch import load_file, save_file

from ember_tamp.atomic import write_via
from ember_tamp.errors import BadInput, Problem
from ember_tamp.learning.config import LearnerConfig
from ember_tamp.learning.models import MEMBER, ColourCue, Dynamics, EmberModel, is_member, member_stage, skill_of

KIND = "ember-tamp learner"


TARGET_PREFIX = "f_Q_target."


def save(
    model: EmberModel,
    path: Path,
    domain_sha256: str,
    extra: dict[str, Any] | None = None,
    half: bool = False,
    shipping: bool = False,
) -> None:
    """Write the model's weights and metadata to ``path`` atomically.

    ``half`` stores floats as fp16; ``shipping`` leaves out what only training needs (the Q
    target networks; loading starts them as copies of the Q-functions).
    """
    tensors = {
        k: (v.half() if half and v.is_floating_point() else v).contiguous()
        for k, v in model.state_dict().items()
        if not (shipping and k.startswith(TARGET_PREFIX))
    }
    meta = {
        "kind": KIND,
        "domain_sha256": domain_sha256,
        "cameras": list(model.cfg.cameras),
        "input_shape": [len(model.cfg.cameras), model.cfg.image_size, model.cfg.image_size, 3],
        "stages": model.stages,
        "dynamics": model.own_dynamics,
        "cues": model.own_cues,
        "memory": sorted(model.memory),
        "config": model.cfg.model_dump(mode="json"),
        **(extra or {}),
    }
    write_via(path, lambda tmp: save_file(tensors, tmp, metadata={"ember": json.dumps(meta)}))


def read_metadata(path: Path) -> dict[str, Any]:
    from safetensors import safe_open

    if not path.exists():
        raise BadInput(Problem("no such checkpoint", path))
    try:
        with safe_open(str(path), framework="pt") as f:
            meta = (f.metadata() or {}).get("ember")
    except Exception as e:  # a file that is not safetensors
        raise BadInput(Problem(f"not a safetensors checkpoint ({e})", path)) from None
    if meta is None:
        raise BadInput(Problem("a safetensors file without ember-tamp metadata", path))
    data: dict[str, Any] = json.loads(meta)
    if data.get("kind") != KIND:
        raise BadInput(Problem(f"expected weights of kind {KIND!r}, found {data.get('kind')!r}", path))
    return data


def load(
    path: Path, domain_sha256: str | None = None, cameras: tuple[str, ...] | None = None
) -> tuple[EmberModel, dict[str, Any]]:
    """The model saved at ``path``; BadInput if it was trained for another domain or cameras."""
    meta = read_metadata(path)
    if domain_sha256 is not None and meta["domain_sha256"] != domain_sha256:
        raise BadInput(
            Problem(
                "the weights were trained for another version of the domain file "
                f"(sha256 {meta['domain_sha256'][:12]}…, this one is {domain_sha256[:12]}…)",
                path,
            )
        )
    if cameras is not None and tuple(meta["cameras"]) != tuple(cameras):
        raise BadInput(
            Problem(
                f"the weights expect cameras {meta['cameras']}, but the scene is configured for {list(cameras)}", path
            )
        )
    cfg = LearnerConfig.model_validate(meta["config"])
    model = EmberModel(cfg)
    for skill in meta.get("cues", []):  # the shapes first; every weight and buffer is loaded below
        model.cue_own[skill] = ColourCue(len(cfg.cameras), cfg.image_size)
    model.memory = set(meta.get("memory", []))  # before the heads: their width depends on it
    for stage in meta["stages"]:
        model.add_stage(stage)
    for skill in meta.get("dynamics", []):
        model.set_dynamics(skill, Dynamics(model.latent_dim_of(skill), cfg.hidden))
    state = {k: v.float() if v.is_floating_point() else v for k, v in load_file(str(path)).items()}
    if not any(k.startswith(TARGET_PREFIX) for k in state):  # shipped weights: targets from Q
        state.update({TARGET_PREFIX + k[len("f_Q.") :]: v for k, v in state.items() if k.startswith("f_Q.")})
    model.load_state_dict(state)
    return model, meta


def save_optimizer(opt: torch.optim.Optimizer, path: Path) -> None:
    """The optimiser's state, for resuming (not shipped; torch's format)."""
    write_via(path, lambda tmp: torch.save(opt.state_dict(), tmp))


#: What the heads' shapes and inputs depend on: a donor of heads must agree on all of it (its colour
#: cue aside, which a skill may bring as its own into weights without one).
HEAD_KEYS = ("method", "cameras", "image_size", "encoder", "z_dim", "channels", "hidden", "head_layers")


def _same_weights(a: torch.nn.Module, b: torch.nn.Module | None) -> bool:
    """Whether two modules hold the same parameters and buffers, to fp16's precision.

    Shipped weights are fp16. Used for one encoder, or one fitting of a colour cue: a run begun
    --pretrained-from the other adopts both.
    """
    if b is None:
        return False
    theirs = b.state_dict()
    return all(torch.allclose(v, theirs[k], rtol=1e-3, atol=1e-4) for k, v in a.state_dict().items())


def graft(base: EmberModel, donor: EmberModel, skills: list[str], donor_path: Path) -> EmberModel:
    """``base`` with the stage heads of ``skills`` taken from ``donor`` (base's own for them dropped).

    Each skill's heads (classifier, Q-function, value) read the latent of f_enc, so they move
    between two models that share the encoder: a run begun with ``--pretrained-from`` the base's
    run under ``schedule: frozen-latent``. A skill's heads and the f_T its MPC rolls go together
    (docs/journal.md measured the donor's heads with the base's f_T: they lost most of their
    successes), so the grafted skill also takes the donor's f_T as its own
    (``EmberModel.dynamics``); every other skill keeps the base's heads and shared f_T.

    A donor skill that read a colour cue the base lacks (``cue: rare-colour`` on a base without
    it) brings that cue as its own (``EmberModel.cue_own``): only its heads and f_T read it.
    BadInput if the encoders or the head shapes differ, the donor has no heads for a skill, or the
    base's latent has a cue that the donor's heads never read.
    """
    differ = [k for k in HEAD_KEYS if getattr(base.cfg, k) != getattr(donor.cfg, k)]
    if differ:
        raise BadInput(Problem(f"these heads were trained with another {', '.join(differ)}", donor_path))
    if base.cue is not None and donor.cfg.cue != base.cfg.cue:
        raise BadInput(
            Problem(f"these heads read no colour cue, but the weights' latent has one ({base.cfg.cue})", donor_path)
        )
    if not _same_weights(donor.f_enc, base.f_enc):
        raise BadInput(
            Problem("these heads read another encoder's latent (start the run with --pretrained-from)", donor_path)
        )
    model = copy.deepcopy(base)
    for skill in skills:
        given = donor.stages_of(skill)
        if not given:
            has = ", ".join(sorted({skill_of(s) for s in donor.stages})) or "none"
            raise BadInput(Problem(f"no heads for skill {skill!r} here; it has {has}", donor_path))
        _drop_members(model, skill)  # they acted with the heads replaced here
        for stage in model.stages_of(skill):
            model.remove_stage(stage)
        cue = donor.cue_of(skill)
        model.set_cue(skill, None if cue is None or _same_weights(cue, base.cue) else cue)
        model.memory.discard(skill)
        if donor.reads_memory(skill):  # before its heads are made: they read the memory too
            model.memory.add(skill)
        for stage in given:
            model.copy_stage(stage, donor)
        model.set_dynamics(skill, donor.dynamics(given[0]))
    return model


def add_members(base: EmberModel, donor: EmberModel, skills: list[str], donor_path: Path) -> EmberModel:
    """``base`` with ``donor``'s heads and f_T for ``skills`` added as ensemble members (ours).

    A member acts with the skill's own heads (``EmberModel.members``): its classifiers' mean is
    each stage's success probability, and Eq. 5 scores a candidate by the members' mean score,
    each rolled through its own f_T. The donor must share the encoder (a run begun with
    ``--pretrained-from`` these weights) and train the same stages; a skill with a colour cue of
    its own takes no members. BadInput otherwise.
    """
    if not _same_weights(donor.f_enc, base.f_enc):
        raise BadInput(
            Problem("these heads read another encoder's latent (start the run with --pretrained-from)", donor_path)
        )
    model = copy.deepcopy(base)
    for skill in skills:
        mine = [s.partition("/")[2] for s in model.stages_of(skill)]
        given = donor.stages_of(skill)
        if not mine:
            raise BadInput(Problem(f"these weights have no heads for {skill!r} to add members to", donor_path))
        if [s.partition("/")[2] for s in given] != mine:
            theirs = ", ".join(s.partition("/")[2] for s in given) or "none"
            raise BadInput(
                Problem(f"a member must train {skill}'s stages ({', '.join(mine)}); these have {theirs}", donor_path)
            )
        if skill in model.cue_own or donor.cue_of(skill) is not None or model.cue is not None:
            raise BadInput(Problem(f"{skill} reads a colour cue; members are for skills without one", donor_path))
        if donor.reads_memory(skill) != model.reads_memory(skill):
            has = "reads" if model.reads_memory(skill) else "does not read"
            raise BadInput(Problem(f"{skill} {has} the gripper memory here, and these heads differ", donor_path))
        i = len(model.members(model.stages_of(skill)[0]))
        if model.reads_memory(skill):
            model.memory.add(skill_of(member_stage(given[0], i)))
        for stage in given:
            model.copy_stage(stage, donor, as_stage=member_stage(stage, i))
        model.set_dynamics(skill_of(member_stage(given[0], i)), donor.dynamics(given[0]))
    return model


def take_classifiers(base: EmberModel, donor: EmberModel, names: list[str], donor_path: Path) -> EmberModel:
    """``base`` with the success classifiers f_R of ``names`` taken from ``donor`` (ours).

    A name is a stage (``skill/stage``) or a skill (all of its stages). Only f_R moves: the
    skill's Q-functions, values and f_T stay the base's, and so do its ensemble members'. A
    last stage's classifier decides when a skill believes itself done and, under the
    grounding's ``--stages`` binding, what an atom reads; a middle stage's decides when the
    policy works with the next stage's Q-function. Both models must read the same latent for the skill
    (one encoder, one colour cue or none) and train the named stages. BadInput otherwise.
    """
    differ = [k for k in HEAD_KEYS if getattr(base.cfg, k) != getattr(donor.cfg, k)]
    if differ:
        raise BadInput(Problem(f"these classifiers were trained with another {', '.join(differ)}", donor_path))
    if not _same_weights(donor.f_enc, base.f_enc):
        raise BadInput(
            Problem("these classifiers read another encoder's latent (start the run --pretrained-from)", donor_path)
        )
    model = copy.deepcopy(base)
    for name in names:
        stages = [name] if "/" in name else model.stages_of(name)
        if not stages:
            has = ", ".join(sorted({skill_of(s) for s in model.stages if not is_member(s)})) or "none"
            raise BadInput(Problem(f"the weights have no skill {name!r} to take classifiers for; they have {has}"))
        for stage in stages:
            if stage not in model.stages:
                has = ", ".join(model.stages_of(skill_of(stage))) or "none"
                raise BadInput(Problem(f"the weights have no stage {stage!r} to take a classifier for; it has {has}"))
            if stage not in donor.stages:
                has = ", ".join(donor.stages_of(skill_of(stage))) or "none"
                raise BadInput(Problem(f"no classifier for {stage!r} here; it has {has}", donor_path))
            cue, theirs = model.cue_of(skill_of(stage)), donor.cue_of(skill_of(stage))
            if (cue is None) != (theirs is None) or (cue is not None and not _same_weights(cue, theirs)):
                raise BadInput(Problem(f"{stage}'s classifier reads another colour cue here", donor_path))
            model.R(stage).load_state_dict(donor.R(stage).state_dict())
    return model


def _drop_members(model: EmberModel, skill: str) -> None:
    """Remove a skill's ensemble members: their heads and their f_T."""
    for stage in [s for s in model.stages if is_member(s) and skill_of(s).partition(MEMBER)[0] == skill]:
        model.remove_stage(stage)
        model.memory.discard(skill_of(stage))
        if skill_of(stage) in model.f_T_own:
            del model.f_T_own[skill_of(stage)]
