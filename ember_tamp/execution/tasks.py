"""Table 2: long-horizon tasks, Algorithm 2 from seeded starts, judged by ground truth.

Each trial samples the goal's ``:init`` (all drawers and the cabinet closed in the shipped
goals) with the seed ``(seed, CRC-32 of the goal's name, trial)`` (on objects other than the
test ones, with ``APART_SALT`` after it: :func:`draw_start`), so every method meets the same
starts, runs the executive within 100 × K* steps and judges the goal by the simulator's
ground truth (closed means shut). ``ember-no-replan`` is EMBER under the paper's Ablation 2;
``oracle-grounded`` (ours) is the oracle's skills grounded by the learned grounding, not the truth:
what the grounding alone lets a run reach.
"""

from __future__ import annotations

import hashlib
import zlib
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import TYPE_CHECKING, Any, NamedTuple

import numpy as np

from ember_tamp.execution.executive import DEFAULT_GROUND_AT
from ember_tamp.execution.registry import LEARNED_METHODS, executor_class
from ember_tamp.skillspec import SkillSpec
from ember_tamp.triallog import skill_settings

if TYPE_CHECKING:
    from ember_tamp.triallog import TrialLog


class TaskMethod(NamedTuple):
    """How Table 2 runs a method: the executor that acts, whether it replans, what grounds it."""

    executor: str
    replan: bool
    grounded: bool  # by the run's learned grounding (``grounder``), not the simulator's truth


# Table 2's methods beyond the executors: EMBER under the paper's Ablation 2, and the oracle's
# skills grounded by the learned grounding instead of the truth (ours: the grounding's ceiling).
TASK_ONLY_METHODS = {
    "ember-no-replan": TaskMethod("ember", replan=False, grounded=True),
    "oracle-grounded": TaskMethod("oracle", replan=True, grounded=True),
}


def task_method(method: str) -> TaskMethod:
    """``method``'s executor, replanning and grounding; an executor's own name runs as itself."""
    return TASK_ONLY_METHODS.get(method) or TaskMethod(method, True, method in LEARNED_METHODS)


def evaluate_tasks(
    domain: Path,
    goals: Iterable[Path],
    method: str,
    trials: int,
    split: str,
    seed: int,
    skills: dict[str, SkillSpec],
    model: Any = None,
    grounder: Any = None,
    progress: Callable[[str, int, int], None] | None = None,
    log: TrialLog | None = None,
    mpc: dict[str, Any] | None = None,
    ground_at: str = DEFAULT_GROUND_AT,
) -> dict[str, dict[str, Any]]:
    """``{goal name: {"successes": k, "trials": n, "believed": b, "steps": [...]}}`` for one method.

    Learned methods act and ground with ``model`` through ``grounder`` (loaded once by the
    caller); the oracle acts with privileged controllers and grounds with the truth. A goal's
    starts are seeded by its name, so it meets the same starts whichever goals run beside it.
    With a ``log`` each trial is recorded as it ends (keyed by the goal's name and the SHA-256 of
    its file), and trials it already holds are not rerun. ``mpc`` overrides the learned skills' MPC
    settings (``eval tasks --mpc``); ``ground_at`` is the executive's (``eval tasks --ground-at``).
    """
    from ember_tamp.execution.executive import Executive
    from ember_tamp.planning.service import PlanningService
    from sim.scene import DeskScene

    executor, replan, grounded = task_method(method)
    results: dict[str, dict[str, Any]] = {}
    cameras = grounder.cameras if grounded else None
    settings = skill_settings(skills.values())  # a goal's trials may run any skill
    for goal in goals:
        service = PlanningService(domain, goal)
        row: dict[str, Any] = {"successes": 0, "trials": trials, "believed": 0, "steps": []}
        key = f"{goal.stem}@{hashlib.sha256(goal.read_bytes()).hexdigest()[:16]}"
        for i in range(trials):
            trial = log.get(key, i, settings) if log is not None else None
            if trial is None:
                # Every trial in a world of its own (0.1 s to build): its outcome depends on its
                # seed alone, not on the goals or trials run before it in this process.
                with DeskScene(cameras=cameras) as scene:
                    draw_start(scene, service, goal.stem, seed, i, split)
                    executive = Executive(
                        scene,
                        service,
                        skills,
                        _executor(executor, service.domain.sha256, seed + i, model, mpc),
                        grounding="classifiers" if grounded else "truth",
                        grounder=grounder if grounded else None,
                        replan=replan,
                        seed=seed + i,
                        ground_at=ground_at,
                    )
                    result = executive.run()
                trial = {
                    "success": result.success,
                    "believed": result.believed_success,
                    "steps": result.steps,
                    "events": result.events,  # why it ended early: the planner's last word, a drawer left ajar
                }
                if log is not None:
                    log.put(key, i, trial, settings)
            row["successes"] += int(trial["success"])
            row["believed"] += int(trial["believed"])
            row["steps"].append(trial["steps"])
            if progress is not None:
                progress(goal.stem, i + 1, row["successes"])
        results[goal.stem] = row
    return results


APART_SALT = 1  # appended to a Table 2 start's seed on validation (and training) objects


def start_seed(goal: str, seed: int, trial: int, split: str) -> list[int]:
    """The seed of Table 2's start ``trial`` of the goal named ``goal`` on ``split``'s objects.

    Test starts keep ``(seed, CRC-32 of goal, trial)``, the seeds every Table 2 figure on test
    objects was measured with. Other splits carry ``APART_SALT`` as well: without it a validation
    start put the same items at the same places as the test start of its index, and
    organize-markers' markers, which differ between splits in their looks alone, made the very
    same runs (the oracle's, action for action), so a choice made on validation starts was made
    on the test's (docs/journal.md, "A forty-ninth session"). Table 1 keeps its validation seeds
    and salts its test ones (``evaluation.trial_seed``); Table 2 the other way round, because
    its test figures are the ones that cost hours to measure again.
    """
    return [seed, zlib.crc32(goal.encode()), trial, *(() if split == "test" else (APART_SALT,))]


def draw_start(scene: Any, service: Any, goal: str, seed: int, trial: int, split: str) -> None:
    """Set ``scene`` to Table 2's start ``trial`` of the goal named ``goal`` (seeded by :func:`start_seed`)."""
    from sim import samplers

    types = {o: t for o, t in service.problem.objects.items() if t in ("item", "marker")}
    rng = np.random.default_rng(start_seed(goal, seed, trial, split))
    samplers.sample_init(scene, service.problem.init, types, rng, split)


def _executor(name: str, domain_sha256: str, seed: int, model: Any, mpc: dict[str, Any] | None = None) -> Any:
    """A fresh executor for one trial: a learned one on the loaded ``model``, or the oracle."""
    cls = executor_class(name)
    if name in LEARNED_METHODS:
        return cls(None, domain_sha256, method=name, seed=seed, model=model, mpc=mpc)
    return cls()
