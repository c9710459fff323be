"""A learned skill as an executor: pixels in, actions out, its stage tracked by its classifiers.

This is all a learned skill ever sees of the world: the camera observation. It encodes it with
f_enc, advances to the next stage when the current stage's classifier fires (f_R^k > 0.5), and
picks its action by latent MPC (Eq. 5) with that stage's Q-function. Ours: with ``mpc.stage_rule:
recheck`` its stage is instead the first whose classifier does not fire, read afresh every
frame, so it can go back; with ``furthest`` the one after the furthest whose classifier fires,
for stages whose conditions follow rather than include one another; a stage named in
``mpc.skip_stages`` is passed over, its classifier moving nothing and its Q-function never
acting. It believes itself done when its last stage's classifier fires (Algorithm 2), or, with
``mpc.stop_frames`` and ``mpc.stop_in_order`` (ours), when it has fired on that many consecutive
frames, counted only once the skill has reached its last stage; with ``mpc.stop_by: grounding``
(ours) the runner hands it the planner's grounding of its action's effects to read instead.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import torch

from ember_tamp.learning.config import LearnerConfig
from ember_tamp.learning.models import ActionSpace, EmberModel, skill_of
from ember_tamp.learning.mpc import select_action


def check_method(model: EmberModel, method: str) -> None:
    """Refuse to run ``method`` on weights that lack its networks (``ember-no-vae`` has pixel heads)."""
    from ember_tamp.errors import BadInput, Problem

    if (method == "ember-no-vae") != model.pixels:
        trained = model.cfg.method
        raise BadInput(
            Problem(
                f"these weights were trained for {trained!r}; {method!r} needs weights trained with "
                f"`method: {'ember-no-vae' if method == 'ember-no-vae' else 'ember'}` in the configuration"
            )
        )


def believed_frames(running: int, p_last: float, at_last_stage: bool, in_order: bool) -> int:
    """The stop rule's count after one more frame: the frames running its last stage's classifier fired.

    With ``in_order`` a frame counts only where the skill had reached its last stage.
    """
    return running + 1 if p_last > 0.5 and (at_last_stage or not in_order) else 0


class EmberPolicy:
    """One skill's stages, run in order on a shared model."""

    def __init__(
        self,
        model: EmberModel,
        stages: list[str],
        cfg: LearnerConfig,
        space: ActionSpace,
        seed: int = 0,
        explore: bool = False,
        grip: float | None = None,
        told: Callable[[], list[bool]] | None = None,
        done: Callable[[np.ndarray], float] | None = None,
    ) -> None:
        """``told``, where given, says per stage whether it holds now, in place of the classifiers.

        It is privileged (the simulator's truth, ``reward: truth``): a diagnostic, never a skill's.
        ``done``, where given, is the probability that an observation shows the skill done, read
        in place of its last stage's classifier for the stop rule (``mpc.stop_by: grounding``: the
        planner's grounding, ``grounder.effects_reader``); the stages still follow the classifiers.
        """
        if not stages:
            raise ValueError("a skill needs at least one stage")
        check_method(model, cfg.method)
        self.model, self.stages, self.cfg, self.space, self.explore = model, stages, cfg, space, explore
        self.told, self.done = told, done
        skipped, last = set(cfg.mpc.skip_stages), len(stages) - 1
        #: the stages before the last that the skill works through (all but those in mpc.skip_stages)
        self.worked = [j for j in range(last) if stages[j].rpartition("/")[2] not in skipped]
        self.skill = skill_of(stages[0])  # whose latent it reads (its own cue, where it has one)
        self.generator = torch.Generator().manual_seed(seed)
        self.rng = np.random.default_rng(seed)
        self.reset(grip)

    def reset(self, grip: float | None = None) -> None:
        """Back to the first stage. ``grip`` is the robot's gripper command as the skill begins.

        That is the robot's own actuator state (the command it last sent, which a real arm reports
        too), not an observation of the world; it matters only to ``mpc.gripper_keep`` and
        ``mpc.gripper_steps: one``, which continue from the command last executed.
        """
        self.k = self._next(-1)  # the first stage worked through
        self.grip: float | None = grip  # the gripper command last executed
        self.open_steps = 0  # under mpc.gripper_latch: the steps executed since (and with) the one that let go
        self.probs: list[float] = [0.0] * len(self.stages)
        self.believed = 0  # the stop rule's frames running (believed_frames)
        self.advancing = 0  # consecutive frames on which the current stage's classifier fired
        self.succeeded = False

    @property
    def stage(self) -> str:
        return self.stages[self.k]

    def observe(self, obs: np.ndarray) -> torch.Tensor:
        """Encode an observation and move through the stages its classifiers say are done."""
        z = self.model.encode(obs[None], self.skill)  # (1, latent), or (1, C, H, W) for ember-no-vae
        if self.told is not None:
            self.probs = [float(held) for held in self.told()]
        else:
            with torch.no_grad():
                self.probs = [float(self.model.success_prob(z, s)[0]) for s in self.stages]
        last = len(self.stages) - 1
        rule = self.cfg.mpc.stage_rule
        if rule == "recheck":  # the first stage whose classifier does not fire
            self.k = next((j for j in self.worked if self.probs[j] <= 0.5), last)
        elif rule == "furthest":  # the stage after the furthest one whose classifier fires
            fired = [j for j in self.worked if self.probs[j] > 0.5]
            self.k = self._next(fired[-1] if fired else -1)
        else:  # on while the current stage's classifier fires (advance_frames running), never back
            self._advance(last)
        p_done = self.probs[-1] if self.done is None else self.done(obs)
        self.believed = believed_frames(self.believed, p_done, self.k == last, self.cfg.mpc.stop_in_order)
        self.succeeded = self.believed >= self.cfg.mpc.stop_frames
        return z

    def _advance(self, last: int) -> None:
        while self.k < last and self.probs[self.k] > 0.5:  # (a skipped stage is never the current one)
            self.advancing += 1
            if self.advancing < self.cfg.mpc.advance_frames:
                return
            self.k, self.advancing = self._next(self.k), 0
        self.advancing = 0

    def _next(self, k: int) -> int:
        """The stage after ``k`` that the skill works through (the last is never skipped)."""
        return next((j for j in self.worked if j > k), len(self.stages) - 1)

    def random_action(self) -> np.ndarray:
        """A uniformly random action (exploration, and the random-action data of frozen-latent).

        With ``mpc.gripper_keep`` > 0 its gripper command tends to keep the last one; with
        ``mpc.gripper_steps == "one"`` it keeps it (once there is one), so only MPC changes it; with
        ``mpc.wrist: fixed`` it does not turn the wrist; with ``mpc.gripper_latch`` it stays open once
        the hand has let go.
        """
        mpc = self.cfg.mpc
        random: np.ndarray = self.space.sample_sequences(
            1, 1, mpc.gripper_keep, self.grip, self.generator, fixed_wrist=mpc.wrist == "fixed", latch=mpc.gripper_latch
        )[0, 0].numpy()
        if mpc.gripper_steps == "one" and self.grip is not None:
            random[4] = self.grip
        self._executed(float(random[4]))
        return random

    def _executed(self, grip: float) -> None:
        self.grip = grip
        if self.cfg.mpc.gripper_latch and grip < 0.5:
            self.open_steps += 1

    @property
    def ended(self) -> bool:
        """Whether the skill is over by ``mpc.release_steps``: that many steps since the one that let go."""
        steps = self.cfg.mpc.release_steps
        return steps > 0 and self.open_steps > steps

    def act(self, obs: np.ndarray) -> np.ndarray:
        """The next action for an uint8 observation (n_cameras, H, W, 3)."""
        return self.choose(self.observe(obs))

    def choose(self, z: torch.Tensor) -> np.ndarray:
        """The next action from an already observed latent (``observe``'s return)."""
        if self.explore and self.rng.random() < self.cfg.epsilon:
            return self.random_action()
        chosen = select_action(
            self.model, z, self.stage, self.cfg.mpc, self.space, self.cfg.method, self.generator, self.grip
        )
        action: np.ndarray = chosen.numpy().copy()
        self._executed(float(action[4]))
        if self.explore and self.cfg.noise_cm > 0:
            action[:3] += self.rng.normal(0.0, self.cfg.noise_cm, size=3)
        return action
