"""Search back-ends, found by name through a table of lazy ``module:Class`` entries.

An engine turns a closed-world state (its true atoms) into a shortest sequence of ground
actions, or says there is none. It is built once per problem and reused for every replan.
Listing the table imports nothing; an engine's module is imported when it is first made.
"""

from __future__ import annotations

import contextlib
import importlib
import tempfile
import time
from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol

from ember_tamp.errors import BadInput, Problem, closest

if TYPE_CHECKING:
    from ember_tamp.planning.service import PlanningService

Step = tuple[str, tuple[str, ...]]


class Engine(Protocol):
    """What the planning service asks of a back-end."""

    name: str
    optimal: bool

    def solve(self, state: frozenset[str], deadline: float) -> list[Step] | None:
        """A plan from ``state``; None when proven unsolvable; SearchTimeout past ``deadline``."""
        ...


@dataclass(frozen=True)
class EngineSpec:
    """One row of the engine table: a name, a lazy entry point, and what it guarantees."""

    name: str
    entry_point: str
    optimal: bool
    summary: str

    def make(self, service: PlanningService) -> Engine:
        module, _, attr = self.entry_point.partition(":")
        cls = getattr(importlib.import_module(module), attr)
        engine: Engine = cls(service)
        return engine


ENGINES: dict[str, EngineSpec] = {
    spec.name: spec
    for spec in (
        EngineSpec(
            "pyperplan",
            "ember_tamp.planning.engines:PyperplanBFS",
            optimal=True,
            summary="pyperplan's grounding, breadth-first search on bit sets (shortest plans, real time limit)",
        ),
        EngineSpec(
            "fast-downward",
            "ember_tamp.planning.engines:FastDownward",
            optimal=True,
            summary="up-fast-downward's optimal configuration (A* with an admissible heuristic), one process per call",
        ),
    )
}


def engine_spec(name: str) -> EngineSpec:
    """The table row for ``name``, or BadInput naming the closest known engine."""
    try:
        return ENGINES[name]
    except KeyError:
        known = ", ".join(ENGINES)
        raise BadInput(
            Problem(f"unknown planner {name!r}; known planners: {known}", hint=closest(name, ENGINES))
        ) from None


class PyperplanBFS:
    """Shortest plans by breadth-first search over the service's pyperplan grounding."""

    name = "pyperplan"
    optimal = True

    def __init__(self, service: PlanningService) -> None:
        self._task = service.ground_task

    def solve(self, state: frozenset[str], deadline: float) -> list[Step] | None:
        plan = self._task.search(self._task.encode(state), deadline)
        if plan is None:
            return None
        return [_split(op.name) for op in plan]


class FastDownward:
    """up-fast-downward's optimal planner on the original problem with a new initial state."""

    name = "fast-downward"
    optimal = True

    def __init__(self, service: PlanningService) -> None:
        from unified_planning.engines import PlanGenerationResultStatus as Status

        self._service = service
        self._planner = service.environment.factory.OneshotPlanner(name="fast-downward-opt")
        self._solved = {Status.SOLVED_OPTIMALLY, Status.SOLVED_SATISFICING}
        self._unsolvable = {Status.UNSOLVABLE_PROVEN, Status.UNSOLVABLE_INCOMPLETELY}
        self._timeout = Status.TIMEOUT

    def solve(self, state: frozenset[str], deadline: float) -> list[Step] | None:
        from ember_tamp.planning.task import SearchTimeout

        problem = self._service.problem_with_initial_state(state)
        remaining = deadline - time.perf_counter()
        if remaining <= 0:
            raise SearchTimeout
        # Fast Downward's driver writes its translation (output.sas) to the working directory and
        # leaves it there when the time limit kills it: run it in a scratch directory instead.
        with tempfile.TemporaryDirectory(prefix="ember-tamp-fd-") as scratch, contextlib.chdir(scratch):
            result = self._planner.solve(problem, timeout=remaining)
        if result.status in self._solved:
            return [(a.action.name, tuple(str(p) for p in a.actual_parameters)) for a in result.plan.actions]
        if result.status in self._unsolvable:
            return None
        if result.status == self._timeout:
            raise SearchTimeout
        raise RuntimeError(f"fast-downward ended with status {result.status.name}")


def _split(name: str) -> Step:
    action, *args = name.strip("()").split()
    return action, tuple(args)
