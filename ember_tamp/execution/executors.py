"""Skill executors: what runs one PDDL action in the world, one 5-D action at a time.

An executor is given the step to run and then asked for an action per observation; it returns
None when it has nothing more to do. Ordinary failure is a result the executive observes (the
success classifiers, or the judge in reference runs), never an exception. Only executors that
declare themselves ``privileged`` (the oracle, scripted preludes) are handed the simulator;
learned executors see the observation alone.

A class fails when it is defined without a ``name`` (checked in ``__init_subclass__``), not when
it is first run.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np

from ember_tamp.errors import BadInput, Problem
from ember_tamp.execution.registry import PRELUDES
from ember_tamp.planning.service import Step
from ember_tamp.skillspec import SkillSpec

if TYPE_CHECKING:
    import torch

    from ember_tamp.learning.models import ActionSpace


class Executor(ABC):
    """Runs skills. Subclasses set ``name`` (and ``privileged`` if they read the simulator)."""

    name: ClassVar[str]
    privileged: ClassVar[bool] = False
    # Whether ``believes_done`` can ever be True (the learned skills); by default, whether the
    # class overrides it, so a plug-in executor with a detector of its own needs say nothing.
    detects_success: ClassVar[bool] = False

    def __init_subclass__(cls, **kwargs: Any) -> None:
        super().__init_subclass__(**kwargs)
        if not getattr(cls, "__abstractmethods__", None) and not isinstance(cls.__dict__.get("name"), str):
            raise TypeError(f"executor {cls.__qualname__} must set a class attribute `name`")
        if "detects_success" not in cls.__dict__ and "believes_done" in cls.__dict__:
            cls.detects_success = True

    @abstractmethod
    def begin(self, step: Step, spec: SkillSpec, scene: Any | None) -> None:
        """Start running ``step``; ``scene`` is the simulator only for privileged executors."""

    @abstractmethod
    def act(self, obs: np.ndarray) -> np.ndarray | None:
        """The next 5-D action for an observation, or None when the executor is done."""

    def believes_done(self) -> bool:
        """Whether the executor's own success detection fired (learned: the last stage's classifier)."""
        return False

    def robot_gripper(self, command: float) -> None:
        """The gripper command the robot last executed, told before ``begin``.

        That is the robot's own actuator state (the command it last sent, which a real arm
        reports too), not an observation of the world, so unprivileged executors may have it.
        Ignored unless an executor needs it.
        """
        return None

    def effects_reader(self, read: Callable[[np.ndarray], float] | None) -> None:
        """How the planner's grounding reads the next step's effects from an observation, told before ``begin``.

        None where the run has no such grounding (``--grounding truth``) or it reads none of the
        action's effects. Ignored unless an executor stops by it (a learned skill whose
        ``mpc.stop_by`` is ``grounding``).
        """
        return None


class OracleExecutor(Executor):
    """The privileged oracle controllers of ``sim/oracle.py``: a reference, never a learned skill."""

    name = "oracle"
    privileged = True

    def begin(self, step: Step, spec: SkillSpec, scene: Any | None) -> None:
        from sim import oracle

        assert scene is not None, "the oracle reads the simulator"
        targets = tuple(a for a in step.args if a != "robot")
        self._controller = oracle.ORACLES[spec.action](scene, targets)

    def act(self, obs: np.ndarray) -> np.ndarray | None:
        return next(self._controller, None)


class PerturbedOracle(OracleExecutor):
    """The oracle, each of its actions replaced with chance ``noise`` by a uniformly random one.

    Its controllers read the scene when resumed, so they recover: items are knocked, dropped and
    grasped again, as in a learning robot's own trajectories (the grounding heads' frames).
    """

    name = "oracle-perturbed"

    def __init__(self, noise: float, generator: torch.Generator, space: ActionSpace) -> None:
        self.noise, self.generator, self.space = noise, generator, space

    def act(self, obs: np.ndarray) -> np.ndarray | None:
        import torch

        action = super().act(obs)
        if action is not None and self.noise and float(torch.rand(1, generator=self.generator)) < self.noise:
            return self.space.sample(1, self.generator)[0].numpy()
        return action


class LearnedExecutor(Executor):
    """EMBER's learned skills (or a comparison method's): latent MPC from pixels, stages tracked."""

    name = "ember"

    def __init__(
        self,
        weights: Path,
        domain_sha256: str,
        method: str | None = None,
        seed: int = 0,
        model: Any = None,
        mpc: dict[str, Any] | None = None,
    ) -> None:
        """Load the skills from ``weights``, or use an already loaded ``model`` (read from them).

        ``mpc`` (a command line's ``--mpc``) overrides every skill's MPC settings, over its YAML's.
        """
        from ember_tamp.learning import checkpoint
        from ember_tamp.learning.models import ActionSpace

        self.model = model if model is not None else checkpoint.load(weights, domain_sha256)[0]
        self.cfg = self.model.cfg if method is None else self.model.cfg.model_copy(update={"method": method})
        self.space = ActionSpace()
        self.seed = seed
        self.mpc = mpc
        self._policy: Any = None
        self._grip: float | None = None
        self._effects: Callable[[np.ndarray], float] | None = None

    def robot_gripper(self, command: float) -> None:
        self._grip = float(command)  # where mpc.gripper_keep continues from (EmberPolicy's grip)

    def effects_reader(self, read: Callable[[np.ndarray], float] | None) -> None:
        self._effects = read  # what mpc.stop_by: grounding stops on (EmberPolicy's done)

    def begin(self, step: Step, spec: SkillSpec, scene: Any | None) -> None:
        from ember_tamp.learning.policy import EmberPolicy
        from ember_tamp.learning.trainer import skill_config, skill_stages

        stages = skill_stages(spec, self.cfg)
        missing = [s for s in stages if s not in self.model.stages]
        if missing:
            raise BadInput(
                Problem(
                    f"the weights have no heads for {', '.join(missing)}: "
                    f"train them with `ember-tamp train --skill {spec.name}`"
                )
            )
        cfg = skill_config(spec, self.cfg, self.mpc)
        self._policy = EmberPolicy(
            self.model,
            stages,
            cfg,
            self.space,
            seed=self.seed,
            grip=self._grip,
            # without the planner's grounding (run --grounding truth judges by the truth) its classifier
            done=self._effects if cfg.mpc.stop_by == "grounding" else None,
        )
        self._grip = self._effects = None  # told afresh before each skill
        self.seed += 1

    def act(self, obs: np.ndarray) -> np.ndarray | None:
        z = self._policy.observe(obs)
        if self._policy.ended:  # mpc.release_steps after the hand let go: the skill is over
            return None
        action: np.ndarray = self._policy.choose(z)
        return action

    def believes_done(self) -> bool:
        return bool(self._policy is not None and self._policy.succeeded)

    @property
    def stage(self) -> str | None:
        return None if self._policy is None else self._policy.stage


class ScriptedPrelude(Executor):
    """A scripted controller that runs before a skill (the marker re-orientation)."""

    name = "scripted"
    privileged = True
    CONTROLLERS: ClassVar[tuple[str, ...]] = PRELUDES

    def __init__(self, which: str) -> None:
        if which not in self.CONTROLLERS:
            raise BadInput(Problem(f"unknown scripted prelude {which!r}; known: {', '.join(self.CONTROLLERS)}"))
        self.which = which

    def begin(self, step: Step, spec: SkillSpec, scene: Any | None) -> None:
        from sim import oracle

        assert scene is not None
        self._controller = oracle.reorient_marker(scene)

    def act(self, obs: np.ndarray) -> np.ndarray | None:
        return next(self._controller, None)
