"""A skill's configuration, ``skills/<name>.yaml``: its PDDL action, its stages, their examples.

EMBER splits a skill into stages, each with its own example images of success (and, in the
learner, its own classifier and Q-function). The last stage's condition is the skill's
post-condition. A stage's ``when`` conditions say, in terms of the simulator's privileged state,
which states are examples of it; they stand in for the person who photographs successes, and
are read only by ``ember-tamp examples`` (see ``sim/stages.py`` for the vocabulary).
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

from ember_tamp import paths
from ember_tamp.errors import BadInput, Problem
from ember_tamp.yamlmodel import load_model


class StageSpec(BaseModel):
    """One stage: a name, what success at it looks like, and when the simulator says it holds."""

    model_config = ConfigDict(frozen=True, extra="forbid")
    name: str = Field(pattern=r"^[a-z][a-z0-9-]*$")
    description: str
    when: tuple[str, ...] = Field(min_length=1)


class SkillSpec(BaseModel):
    """``skills/<name>.yaml``."""

    model_config = ConfigDict(frozen=True, extra="forbid")
    name: str
    action: str
    description: str
    rows: tuple[str, ...] = Field(min_length=1, description="start samplers (rows of the paper's Table 1)")
    stages: tuple[StageSpec, ...] = Field(min_length=1)
    examples: str | None = Field(default=None, description="folder of example images (default skills/<name>/examples)")
    executor: str | None = Field(default=None, description="executor for this skill (default: the run's --executor)")
    prelude: str | None = Field(default=None, description="a scripted controller run first (e.g. reorient-marker)")
    mpc: dict[str, Any] = Field(
        default_factory=dict,
        description="this skill's MPC settings over the run's, in training and at test (MPCConfig's fields: m0, "
        "m1, L, fast, gripper, gripper_steps, gripper_keep, motion_hold, wrist, advance_frames, stage_rule, "
        "skip_stages, stop_frames, stop_in_order); a command line's --mpc and --stop settings still come last",
    )
    path: Path | None = Field(default=None, exclude=True)

    @field_validator("mpc")
    @classmethod
    def _known_mpc(cls, value: dict[str, Any]) -> dict[str, Any]:
        from ember_tamp.errors import closest
        from ember_tamp.learning.config import MPCConfig

        for key in value:
            if key not in MPCConfig.model_fields:
                hint = closest(key, list(MPCConfig.model_fields))
                raise ValueError(f"unknown MPC setting {key!r}" + (f" (did you mean {hint!r}?)" if hint else ""))
        MPCConfig.model_validate(value)
        return value

    @model_validator(mode="after")
    def _skips_are_stages(self) -> SkillSpec:
        from ember_tamp.learning.config import MPCConfig

        problem = self.skip_problem(MPCConfig.model_validate(self.mpc).skip_stages)
        if problem:
            raise ValueError(f"mpc: {problem}")
        return self

    def skip_problem(self, skips: Sequence[str]) -> str | None:
        """What is wrong with ``mpc.skip_stages`` for this skill, or None: a name not its stage's, or its last."""
        from ember_tamp.errors import closest

        names = [st.name for st in self.stages]
        for name in skips:
            if name not in names:
                hint = closest(name, names[:-1])
                return f"skip_stages: {name!r} is not a stage of {self.name} (its stages: {', '.join(names)})" + (
                    f"; did you mean {hint!r}?" if hint else ""
                )
            if name == names[-1]:
                return f"skip_stages: {name!r} is {self.name}'s last stage, which cannot be skipped"
        return None

    def examples_dir(self, stage: str) -> Path:
        """Where the examples of a stage live (a user's own folder, or the generated ones)."""
        root = Path(self.examples) if self.examples else paths.SKILLS / self.name / "examples"
        if not root.is_absolute() and self.path is not None:
            root = self.path.parent / root if self.examples else root
        return root / stage


def load_skill(path: Path) -> SkillSpec:
    """Read one skill file; BadInput names the file and what is wrong in it."""
    return load_model(
        SkillSpec,
        path,
        "no such skill file",
        "expected a mapping with name, action, description, rows and stages",
        empty_ok=False,
        path=path,
    )


#: Where skills come from: a folder (every ``*.yaml`` in it) or one skill file, or several of them.
SkillSources = Path | Sequence[Path]


def skill_sources(sources: SkillSources = paths.SKILLS) -> tuple[Path, ...]:
    """``sources`` as the ordered folders and files to read; files alone go on top of skills/.

    ``--skills my/insert-marker.yaml`` is thus the shipped repertoire with that one skill replaced;
    ``--skills other-folder`` is that folder's skills alone. BadInput for a path that is neither.
    """
    items = (sources,) if isinstance(sources, Path) else tuple(sources)
    for item in items:
        if not item.is_dir() and not (item.is_file() and item.suffix == ".yaml"):
            raise BadInput(Problem("expected a folder of <name>.yaml skill files, or one such file", item))
    if items and not any(item.is_dir() for item in items):
        items = (paths.SKILLS, *items)
    return items


def load_skills(sources: SkillSources = paths.SKILLS) -> dict[str, SkillSpec]:
    """The skills of ``sources`` (``skill_sources``) by name; a later file replaces an earlier skill."""
    out: dict[str, SkillSpec] = {}
    for item in skill_sources(sources):
        for file in sorted(item.glob("*.yaml")) if item.is_dir() else [item]:
            spec = load_skill(file)
            out[spec.name] = spec
    return out


def find_skill(name: str, sources: SkillSources = paths.SKILLS) -> SkillSpec:
    """The skill called ``name``, or BadInput naming the closest one."""
    from ember_tamp.errors import closest

    skills = load_skills(sources)
    if name not in skills:
        where = ", ".join(f"{s}" for s in skill_sources(sources))
        raise BadInput(Problem(f"unknown skill {name!r}; skills are read from {where}", hint=closest(name, skills)))
    return skills[name]
