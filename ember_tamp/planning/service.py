"""The planning service: parse once, then plan and replan from new states in milliseconds.

The closed-loop executive (the paper's Algorithm 2) grounds the state from pixels after every
skill and asks for a new plan from it. Everything that does not depend on the state is done
once here: the domain and problem are checked and parsed (unified-planning's PDDL reader),
negative conditions are compiled away (unified-planning's compiler, since pyperplan takes only
positive ones), the problem is grounded (pyperplan) and a simulator for plan validation is
built (unified-planning's sequential simulator, the engine of its plan validator). A replan
then only encodes the new state, searches, and validates.

States are closed-world sets of true ground atoms written ``(opened left-drawer)``, the same
strings the grounding registry and the simulator's ground truth use.
"""

from __future__ import annotations

import contextlib
import time
import warnings
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ember_tamp.errors import BadInput, PlannerTimeout, Problem, Unsolvable, closest
from ember_tamp.planning.domain import DomainSpec, Literal, load_domain
from ember_tamp.planning.engines import engine_spec
from ember_tamp.planning.lint import ProblemSpec, load_problem
from ember_tamp.planning.task import GroundTask, SearchTimeout, readable

if TYPE_CHECKING:
    import unified_planning.model as upm

DEFAULT_TIMEOUT_S = 30.0


@dataclass(frozen=True)
class Step:
    """One ground action of a plan: one skill to run, e.g. ``(grasp-from-desk robot object1)``."""

    action: str
    args: tuple[str, ...]

    def __str__(self) -> str:
        return f"({' '.join((self.action, *self.args))})"


@dataclass(frozen=True)
class Plan:
    """A validated plan and the states it predicts.

    Attributes:
        steps: the ground actions, in order.
        states: ``states[0]`` is the start, ``states[i]`` the state predicted after step ``i``;
            the executive compares what it grounds from pixels against these.
        planner: the engine that found it; ``optimal`` whether it is a shortest plan.
        seconds: where the time went (``search``, ``validate``, and for the first plan the
            one-time ``parse``, ``compile`` and ``ground``).

    """

    steps: tuple[Step, ...]
    states: tuple[frozenset[str], ...]
    planner: str
    optimal: bool
    seconds: dict[str, float] = field(default_factory=dict)

    @property
    def length(self) -> int:
        """K*: the number of skills to run."""
        return len(self.steps)

    @property
    def unique_skills(self) -> int:
        """K: the number of distinct skills among them."""
        return len({s.action for s in self.steps})

    def to_json(self) -> dict[str, Any]:
        return {
            "plan": [{"action": s.action, "args": list(s.args)} for s in self.steps],
            "length": self.length,
            "unique_skills": self.unique_skills,
            "optimal": self.optimal,
            "planner": self.planner,
            "seconds": {k: round(v, 6) for k, v in self.seconds.items()},
        }


@contextlib.contextmanager
def _quiet() -> Iterator[None]:
    # unified-planning warns that the object `robot` shares its type's name, which the paper's
    # entity table requires and which we allow on purpose (error_used_name = False).
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        yield


def _atom(fluent_exp: upm.FNode) -> str:
    return "(" + " ".join((fluent_exp.fluent().name, *(a.object().name for a in fluent_exp.args))) + ")"


class PlanningService:
    """Plans for one problem of one domain, from its initial state or any later one.

    Args:
        domain_path: the PDDL domain (``domain/ember.pddl``).
        problem_path: a PDDL problem over that domain (``goals/rearrange.pddl``).
        planner: an engine name from :data:`ember_tamp.planning.engines.ENGINES`.

    Raises:
        BadInput: a file is missing, is not PDDL, or does not fit the domain.

    """

    def __init__(self, domain_path: Path, problem_path: Path, planner: str = "pyperplan") -> None:
        spec = engine_spec(planner)  # fail on a bad name before any parsing
        t0 = time.perf_counter()
        self.domain: DomainSpec = load_domain(domain_path)
        self.problem: ProblemSpec = load_problem(problem_path, self.domain)
        self.environment, self.up_problem = _parse(domain_path, problem_path)
        t1 = time.perf_counter()
        self._atoms: dict[str, upm.FNode] = {_atom(f): f for f in self.up_problem.initial_values}
        self._static_predicates = frozenset(self.domain.predicates) - {
            e.predicate for a in self.domain.actions.values() for e in a.effects
        }
        self._true = self.environment.expression_manager.TRUE()
        self._false = self.environment.expression_manager.FALSE()
        self.ground_task, t_compile = self._ground(self.problem.init)
        t2 = time.perf_counter()
        self.engine = spec.make(self)
        self._simulator = self._make_simulator()
        self.setup_seconds = {"parse": t1 - t0, "compile": t_compile, "ground": t2 - t1 - t_compile}
        self.setup_seconds["engine"] = time.perf_counter() - t2

    # -- states ------------------------------------------------------------------------------

    @property
    def initial_state(self) -> frozenset[str]:
        """The problem's ``:init`` as true atoms."""
        return self.problem.init

    @property
    def atoms(self) -> tuple[str, ...]:
        """Every ground atom of the problem, in a stable order."""
        return tuple(self._atoms)

    def check_state(self, state: Iterable[str]) -> frozenset[str]:
        """``state`` as a frozenset, after checking that every atom belongs to this problem."""
        state = frozenset(state)
        unknown = [a for a in state if a not in self._atoms]
        if unknown:
            raise BadInput(
                Problem(
                    f"state atom {a!r} is not a ground atom of problem {self.problem.name}",
                    hint=closest(a, self._atoms),
                )
                for a in unknown
            )
        return state

    def satisfies_goal(self, state: Iterable[str]) -> bool:
        """Whether the goal holds in a closed-world state."""
        true = frozenset(state)
        return all((_lit_atom(g) in true) == g.positive for g in self.problem.goal)

    # -- planning ----------------------------------------------------------------------------

    def plan(self, state: Iterable[str] | None = None, timeout_s: float = DEFAULT_TIMEOUT_S) -> Plan:
        """A validated plan from ``state`` (default: the initial state) to the goal.

        Replanning calls this again with the state grounded after a skill: nothing is parsed or
        grounded again unless a static atom (one no action changes) differs.

        Raises:
            Unsolvable: the goal cannot be reached from ``state``.
            PlannerTimeout: no answer within ``timeout_s`` seconds.

        """
        t0 = time.perf_counter()
        start = self.initial_state if state is None else self.check_state(state)
        seconds: dict[str, float] = {}
        if self._statics(start) != self._statics(self.problem.init):
            self.ground_task, seconds["compile"] = self._ground(start)
            self.engine = engine_spec(self.engine.name).make(self)
            seconds["ground"] = time.perf_counter() - t0 - seconds["compile"]
        t1 = time.perf_counter()
        try:
            found = self.engine.solve(start, deadline=t0 + timeout_s)
        except SearchTimeout:
            raise PlannerTimeout(self.problem.name, timeout_s) from None
        t2 = time.perf_counter()
        if found is None:
            task = self.ground_task
            raise Unsolvable(self.problem.name, [readable(f) for f in task.unreachable_goals(task.encode(start))])
        steps = tuple(Step(a, args) for a, args in found)
        states = self.validate(start, steps)
        t3 = time.perf_counter()
        seconds.update(search=t2 - t1, validate=t3 - t2, total=t3 - t0)
        return Plan(steps, states, self.engine.name, self.engine.optimal, seconds)

    def validate(self, state: frozenset[str], steps: Iterable[Step]) -> tuple[frozenset[str], ...]:
        """Check a plan with unified-planning's simulator; return the states it passes through.

        Every step must be applicable and the goal must hold at the end. This is the check that
        unified-planning's ``SequentialPlanValidator`` makes, on a simulator built once.

        Raises:
            RuntimeError: the plan is invalid (a bug in an engine, never bad input).

        """
        import unified_planning.model as upm

        sim = self._simulator
        current = upm.UPState(
            {f: (self._true if a in state else self._false) for a, f in self._atoms.items()}, self.up_problem
        )
        states = [state]
        for i, step in enumerate(steps, start=1):
            instance = self._instance(step)
            if not sim.is_applicable(current, instance):
                raise RuntimeError(f"invalid plan from {self.engine.name}: step {i} {step} is not applicable")
            current = sim.apply_unsafe(current, instance)
            states.append(frozenset(a for a, f in self._atoms.items() if current.get_value(f).is_true()))
        if not sim.is_goal(current):
            raise RuntimeError(f"invalid plan from {self.engine.name}: the goal does not hold at its end")
        return tuple(states)

    def problem_with_initial_state(self, state: frozenset[str]) -> upm.Problem:
        """The parsed problem with its initial state replaced (for engines that need one)."""
        for atom, f in self._atoms.items():
            self.up_problem.set_initial_value(f, self._true if atom in state else self._false)
        return self.up_problem

    # -- internals ---------------------------------------------------------------------------

    def _statics(self, state: frozenset[str]) -> frozenset[str]:
        return frozenset(a for a in state if a[1:].split(" ", 1)[0].rstrip(")") in self._static_predicates)

    def _instance(self, step: Step) -> upm.ActionInstance:
        import unified_planning.plans as upp

        problem = self.up_problem
        return upp.ActionInstance(problem.action(step.action), tuple(problem.object(o) for o in step.args))

    def _make_simulator(self) -> Any:
        from unified_planning.engines import UPSequentialSimulator

        with _quiet():
            return UPSequentialSimulator(self.up_problem, error_on_failed_checks=False)

    def _ground(self, init: frozenset[str]) -> tuple[GroundTask, float]:
        """Compile negative conditions away (unified-planning) and ground (pyperplan)."""
        from pyperplan.grounding import ground
        from unified_planning.engines import CompilationKind
        from unified_planning.engines.compilers import NegativeConditionsRemover
        from up_pyperplan.engine import EngineImpl

        t0 = time.perf_counter()
        problem = self.problem_with_initial_state(init)
        with _quiet():
            compiled = (
                NegativeConditionsRemover().compile(problem, CompilationKind.NEGATIVE_CONDITIONS_REMOVING).problem
            )
        if {a.name for a in compiled.actions} != set(self.domain.actions):
            raise RuntimeError("negative-conditions compilation renamed actions; cannot map plans back")
        t_compile = time.perf_counter() - t0
        converter = EngineImpl()
        converter.pyp_types = {}
        domain = converter._convert_domain(compiled)
        pyp = converter._convert_problem(domain, compiled)
        # Keep every fact and operator: the task must serve any later initial state.
        task = ground(pyp, remove_statics_from_initial_state=False, remove_irrelevant_operators=False)
        operators = [(op.name, op.preconditions, op.add_effects, op.del_effects) for op in task.operators]
        return GroundTask(task.facts, operators, task.goals), t_compile


def _lit_atom(lit: Literal) -> str:
    return f"({' '.join((lit.predicate, *lit.args))})"


def _parse(domain_path: Path, problem_path: Path) -> tuple[Any, upm.Problem]:
    """unified-planning's reader on files already checked by :mod:`.lint`."""
    from unified_planning.environment import get_environment
    from unified_planning.io import PDDLReader

    # The global environment: up-fast-downward builds expressions in it.
    env = get_environment()
    env.error_used_name = False  # the paper names the robot `robot`, like its type
    env.credits_stream = None
    try:
        with _quiet():
            problem = PDDLReader(environment=env).parse_problem(str(domain_path), str(problem_path))
    except Exception as e:  # the reader raises many kinds; all of them mean bad input here
        raise BadInput(Problem(f"unified-planning could not read it: {e}", problem_path)) from None
    return env, problem
