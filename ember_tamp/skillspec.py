"""A skill's configuration, ``skills/<name>.yaml``: its PDDL action, its stages, their examples.

EMBER splits a skill into stages, each with its own example images of success (and, in the
learner, its own classifier and Q-function). The last stage's condition is the skill's
post-condition. A stage's ``when`` conditions say, in terms of the simulator's privileged state,
which states are examples of it; they stand in for the person who photographs successes, and
are read only by ``ember-tamp examples`` (see ``sim/stages.py`` for the vocabulary).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from pydantic import BaseModel, ConfigDict, Field, field_validator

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
        description="this skill's MPC settings over the run's, in training and at test (MPCConfig's fields: "
        "m0, m1, L, fast, gripper, gripper_steps, gripper_keep); a command line's --mpc settings still come last",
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


def load_skills(directory: Path = paths.SKILLS) -> dict[str, SkillSpec]:
    """Every ``*.yaml`` in the skills directory, by skill name."""
    specs = [load_skill(p) for p in sorted(directory.glob("*.yaml"))]
    return {s.name: s for s in specs}


def find_skill(name: str, directory: Path = paths.SKILLS) -> SkillSpec:
    """The skill called ``name``, or BadInput naming the closest one."""
    from ember_tamp.errors import closest

    skills = load_skills(directory)
    if name not in skills:
        raise BadInput(Problem(f"unknown skill {name!r}; skills are in {directory}/", hint=closest(name, skills)))
    return skills[name]
