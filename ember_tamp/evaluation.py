"""Success as the domain defines it: a skill succeeded when its action's effects hold.

The judge is the simulator's ground truth (a set of true atoms); the definition of success is
the PDDL action, so a new skill needs no success code of its own.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator
from contextlib import contextmanager
from typing import TYPE_CHECKING, Any, NamedTuple

from ember_tamp.errors import BadInput, Problem, closest
from ember_tamp.planning.domain import ActionSchema, DomainSpec, Literal
from ember_tamp.triallog import skill_settings

if TYPE_CHECKING:
    from ember_tamp.skillspec import SkillSpec
    from ember_tamp.triallog import TrialLog

ROBOT = "robot"


def effects_hold(schema: ActionSchema, binding: dict[str, str], atoms: frozenset[str]) -> bool:
    """Whether every effect of ``schema`` under ``binding`` holds in ``atoms`` (closed world)."""
    for effect in schema.effects:
        args = " ".join(binding.get(a, a) for a in effect.args)
        atom = f"({effect.predicate} {args})" if args else f"({effect.predicate})"
        if (atom in atoms) != effect.positive:
            return False
    return True


def skill_success(domain: DomainSpec, action: str, targets: Iterable[str], atoms: frozenset[str]) -> bool:
    """Whether ``action`` succeeded on the robot and any one of ``targets`` (its item argument)."""
    schema = domain.actions[action]
    robot_params = [v for v, t in schema.params if t == "robot"]
    others = [v for v, t in schema.params if t != "robot"]
    base = dict.fromkeys(robot_params, ROBOT)
    if not others:
        return effects_hold(schema, base, atoms)
    if len(others) != 1:
        raise ValueError(f"{action}: success is defined for at most one non-robot parameter")
    return any(effects_hold(schema, {**base, others[0]: t}, atoms) for t in targets)


def _closed_but_ajar(literals: Iterable[Literal], ajar: Iterable[str]) -> list[str]:
    """The locations that the literals require closed but are only ajar (neither open nor shut)."""
    ajar = set(ajar)
    return [lit.args[0] for lit in literals if not lit.positive and lit.predicate == "opened" and lit.args[0] in ajar]


def judge_skill(domain: DomainSpec, action: str, targets: Iterable[str], scene: Any) -> bool:
    """Success of a skill by the simulator's ground truth (privileged: the judge, never a sense).

    Its effects hold, and a location they require closed is shut, not merely ajar.
    """
    from sim import truth

    if not skill_success(domain, action, targets, truth.ground_truth(scene)):
        return False
    return not _closed_but_ajar(domain.actions[action].effects, truth.ajar(scene))


def judge_goal(goal: Iterable[Literal], scene: Any) -> tuple[bool, list[str]]:
    """Whether a goal holds by ground truth (closed means shut), and what it leaves ajar."""
    from sim import truth

    atoms, ajar = truth.ground_truth(scene), truth.ajar(scene)
    goal = list(goal)
    holds = all((f"({' '.join((g.predicate, *g.args))})" in atoms) == g.positive for g in goal)
    left = _closed_but_ajar(goal, ajar)
    return holds and not left, left


#: Executors that need no weights: the privileged oracle, and uniformly random actions.
REFERENCES = ("oracle", "random")
TEST_SALT = 1  # appended to a test trial's seed (trial_seed)


def trial_seed(seed: int, row_index: int, trial: int, split: str) -> list[int]:
    """The seed of one trial of ``evaluate_skills``: its start, and a learned or random executor's draws.

    A test trial's seed carries the split as well. The open and close rows' starts hold no
    objects, so without it their validation and test trials were the same runs, action for
    action, and a skill chosen on validation objects was chosen on its test trials
    (docs/journal.md, "A twenty-second session"). Training and validation objects keep
    ``(seed, row, trial)``, the seeds every validation figure of this project was measured with.
    """
    return [seed, row_index, trial, *((TEST_SALT,) if split == "test" else ())]


def executor_seed(seed: list[int]) -> int:
    """The integer seed a trial's executor draws from (a random executor's generator, a policy's)."""
    import numpy as np

    return int(np.random.default_rng(seed).integers(2**31))


def run_random(scene: Any, max_steps: int, seed: list[int], keep: float = 0.0) -> None:
    """``max_steps`` uniformly random actions of the paper's 5-D action space (``ActionSpace.sample``).

    With ``keep`` > 0 (a skill's ``mpc.gripper_keep``) the gripper command persists as that
    skill's MPC samples it, from the robot's command at the start; ``keep = 0`` draws exactly
    what ``ActionSpace.sample`` does.
    """
    import torch

    from ember_tamp.learning.models import ActionSpace

    generator = torch.Generator().manual_seed(executor_seed(seed))
    for a in ActionSpace().sample_sequences(1, max_steps, keep, scene.gripper, generator)[0].numpy():
        scene.step(a)


class Trial(NamedTuple):
    """One seeded trial of a Table 1 row, set up in a world of its own (``trial_world``)."""

    scene: Any  # the DeskScene, its start in place
    start: Any  # samplers.Start: the row's action and its targets
    seed: list[int]  # trial_seed: the start's draws, and the executor's


@contextmanager
def trial_world(row: str, trial: int, split: str, seed: int, cameras: tuple[str, ...] | None) -> Iterator[Trial]:
    """Trial ``trial`` of ``row`` as ``evaluate_skills`` sets it up: a new world, the row's seeded start.

    The world is closed when the ``with`` block ends. Every trial in a world of its own (0.1 s to
    build), so its outcome depends on its seed alone, not on the rows or trials run before it.
    """
    import numpy as np

    from sim import samplers
    from sim.scene import DeskScene

    with DeskScene(cameras=cameras) as scene:
        drawn = trial_seed(seed, samplers.SKILL_ROWS.index(row), trial, split)
        start = samplers.sample_skill(scene, row, np.random.default_rng(drawn), split)
        assert start.action is not None
        yield Trial(scene, start, drawn)


def start_action(row: str) -> str:
    """The action whose start a Table 1 row sets (``grasp-from-desk/clutter``: ``grasp-from-desk``)."""
    return row.split("/")[0]


def evaluate_skills(
    domain: DomainSpec,
    rows: Iterable[str],
    trials: int,
    split: str,
    seed: int,
    executor: str = "oracle",
    max_steps: int = 100,
    progress: Callable[[str, int, int], None] | None = None,
    model: Any = None,
    skills: dict[str, Any] | None = None,
    mpc: dict[str, Any] | None = None,
    log: TrialLog | None = None,
    skill: str | None = None,
    grounder: Any = None,
) -> dict[str, dict[str, int]]:
    """Run each skill row ``trials`` times from seeded starts; count successes by ground truth.

    With ``skill`` (a name in ``skills``) that skill runs from each of ``rows``' starts and is
    judged by its own action's effects, as in training (a new skill may practise on another
    action's row); its results are keyed ``<row>`` where the row is its own action's, else
    ``<skill>@<row>``.

    ``executor`` is ``oracle`` (privileged, a reference), ``random`` (uniformly random actions
    for all ``max_steps``, seeded per trial, their gripper command as persistent as the skill's
    own MPC samples it: what motion without learning scores from the same starts, another
    reference), or a learned method run on ``model``
    (EMBER's trained weights, loaded once): it acts from pixels until its skill's last-stage
    classifier fires or ``max_steps`` (the paper's 100) are spent; ``mpc`` overrides the MPC
    settings (e.g. ``{"fast": False}`` for the paper's). Returns ``{row: {"successes": k,
    "trials": n}}``. Trial ``i`` of row ``r`` starts from the seed ``(seed, r, i)`` (on test
    objects ``(seed, r, i, 1)``: ``trial_seed``), so a row's starts do not depend on which other
    rows run, and every method meets the same starts. A skill whose ``mpc.stop_by`` is
    ``grounding`` stops when ``grounder`` (the planner's, loaded once) reads its action's effects.
    With a ``log`` each trial is recorded as it ends, and trials it already holds are not rerun.
    """
    from ember_tamp.execution.registry import LEARNED_METHODS
    from ember_tamp.grounding.grounder import effects_reader
    from sim import oracle

    if executor not in REFERENCES and executor not in LEARNED_METHODS:
        names = (*REFERENCES, *LEARNED_METHODS)
        raise BadInput(
            Problem(f"unknown executor {executor!r}; executors are {', '.join(names)}", hint=closest(executor, names))
        )
    if executor not in REFERENCES and (model is None or skills is None):
        raise ValueError("a learned executor needs the trained model and the skill specs")
    if skill is not None and executor in REFERENCES:
        raise BadInput(Problem(f"{executor} runs the rows' own starts; --skill needs a learned executor"))
    judged = skills[skill].action if skills is not None and skill is not None else None  # else the row's own
    keeps: dict[str, float] = {}  # random: each skill's own gripper_keep, as its MPC samples
    if executor == "random" and skills is not None:
        from ember_tamp.learning.config import LearnerConfig
        from ember_tamp.learning.trainer import skill_config

        run = {skill or start_action(row) for row in rows}  # the skills these rows run (--mpc may name their stages)
        keeps = {name: skill_config(skills[name], LearnerConfig(), mpc).mpc.gripper_keep for name in run}
    cameras = tuple(model.cfg.cameras) if model is not None else None
    results: dict[str, dict[str, int]] = {}
    for row in rows:
        key = row if judged in (None, start_action(row)) else f"{skill}@{row}"
        spec = skills[skill or start_action(row)] if skills is not None else None
        settings = skill_settings([spec]) if spec is not None else None
        # the skill's effects as the grounding reads them (mpc.stop_by: grounding), once per row
        done = effects_reader(grounder, domain.actions[spec.action]) if grounder and spec is not None else None
        wins = 0
        for i in range(trials):
            recorded = log.get(key, i, settings) if log is not None else None
            if recorded is not None:
                wins += bool(recorded["success"])
                if progress is not None:
                    progress(key, i + 1, wins)
                continue
            with trial_world(row, i, split, seed, cameras) as (scene, start, trial):
                if executor == "oracle":
                    oracle.run(scene, oracle.ORACLES[start.action](scene, start.targets), max_steps)
                elif executor == "random":
                    run_random(scene, max_steps, trial, keeps.get(skill or start.action, 0.0))
                else:
                    assert spec is not None
                    run_learned(scene, model, spec, executor, max_steps, trial, mpc, done=done)
                success = judge_skill(domain, judged or start.action, start.targets, scene)
            wins += success
            if log is not None:
                log.put(key, i, {"success": success}, settings)
            if progress is not None:
                progress(key, i + 1, wins)
        results[key] = {"successes": wins, "trials": trials}
    return results


def stages_told(scene: Any, spec: SkillSpec, stages: list[str]) -> Callable[[], list[bool]]:
    """``run_learned(told=True)``: per stage key, whether its conditions hold now (privileged).

    The perfect classifier of the ``reward: truth`` diagnostic at test time; in training the
    collecting policy reads the same check from the episode's record (``Trainer._collect``).
    """
    from sim import stages as stages_sim
    from sim import truth

    when = {f"{spec.name}/{s.name}": s.when for s in spec.stages}

    def told() -> list[bool]:
        now = truth.ground_truth(scene)
        return [stages_sim.stage_holds(scene, when[s], now) for s in stages]

    return told


def run_learned(
    scene: Any,
    model: Any,
    spec: Any,
    method: str,
    max_steps: int,
    seed: list[int],
    mpc: dict[str, Any] | None,
    stop_when_believed: bool = True,
    on_step: Callable[[int, Any], None] | None = None,
    told: bool = False,
    done: Callable[[Any], float] | None = None,
) -> int | None:
    """One learned skill from pixels, for up to ``max_steps``; the step of its first believed success.

    The skill stops when its last-stage classifier fires (Table 1's protocol), unless
    ``stop_when_believed`` is False (docs/results/no_early_stop.py). ``on_step(t, policy)`` is
    called after the skill has observed frame ``t`` and before it acts (docs/results/stop_rules.py
    reads the stages' beliefs there), and once more after the last step. Returns that step, or
    None if the classifier never fired. With ``told`` the skill's stages are read from the
    simulator's truth instead of its classifiers (``reward: truth``'s diagnostic; privileged).
    ``done`` reads the skill's effects from an observation (``grounder.effects_reader``); a skill
    whose ``mpc.stop_by`` is ``grounding`` stops on it, and needs it unless it is never stopped
    (then, without it, the belief returned is its classifier's).
    """
    from ember_tamp.learning.models import ActionSpace
    from ember_tamp.learning.policy import EmberPolicy
    from ember_tamp.learning.trainer import skill_config, skill_stages

    cfg = skill_config(spec, model.cfg.model_copy(update={"method": method}), mpc)
    stages = skill_stages(spec, cfg)
    missing = [s for s in stages if s not in model.stages]
    if missing:
        raise BadInput(Problem(f"the weights have no heads for {', '.join(missing)}: train `{spec.name}` first"))
    told_by = stages_told(scene, spec, stages) if told else None
    if cfg.mpc.stop_by == "grounding" and done is None and stop_when_believed:
        raise BadInput(
            Problem(
                f"`{spec.name}` stops by the grounding (mpc.stop_by), and none was loaded that reads its "
                f"action's effects (domain/grounding.yaml); `--stop paper` stops it by its classifier"
            )
        )
    reader = done if cfg.mpc.stop_by == "grounding" else None
    policy = EmberPolicy(
        model, stages, cfg, ActionSpace(), executor_seed(seed), grip=scene.gripper, told=told_by, done=reader
    )
    first: int | None = None
    for t in range(max_steps + 1):
        z = policy.observe(scene.render())
        if on_step is not None:
            on_step(t, policy)
        if policy.succeeded and first is None:
            first = t
            if stop_when_believed:
                break
        if t == max_steps or policy.ended:  # mpc.release_steps after the hand let go: the skill is over
            break
        scene.step(policy.choose(z))
    return first
