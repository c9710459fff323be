"""The planning service: shortest validated plans, cheap replanning, a time limit that holds."""

from __future__ import annotations

import time
from pathlib import Path

import pytest
from catalog import SOLVABLE, UNSOLVABLE, Case, big_problem

from ember_tamp.errors import BadInput, PlannerTimeout, Unsolvable
from ember_tamp.planning.service import PlanningService, Step

PLANNERS = ("pyperplan", "fast-downward")


@pytest.mark.parametrize("planner", PLANNERS)
@pytest.mark.parametrize("case", SOLVABLE, ids=lambda c: c.name)
def test_optimal_length(case: Case, planner: str, domain_path: Path, tmp_path: Path) -> None:
    service = PlanningService(domain_path, case.write(tmp_path), planner=planner)
    plan = service.plan()
    assert plan.length == case.optimal
    if case.unique is not None:
        assert plan.unique_skills == case.unique
    assert plan.optimal and plan.planner == planner
    assert len(plan.states) == plan.length + 1
    assert plan.states[0] == service.initial_state
    assert service.satisfies_goal(plan.states[-1])
    assert not any(service.satisfies_goal(s) for s in plan.states[:-1])


@pytest.mark.parametrize("case", SOLVABLE, ids=lambda c: c.name)
def test_replan_from_every_state_along_the_plan(case: Case, domain_path: Path, tmp_path: Path) -> None:
    service = PlanningService(domain_path, case.write(tmp_path))
    plan = service.plan()
    for i, state in enumerate(plan.states):
        assert service.plan(state).length == plan.length - i  # an optimal plan's suffix is optimal


def test_replan_after_a_perturbation(domain_path: Path) -> None:
    """A drawer that slid shut and a dropped object: the new plan reopens and regrasps."""
    service = PlanningService(domain_path, Path("goals/rearrange.pddl"))
    plan = service.plan()
    after_grasp = next(s for s in plan.states if "(in object1 robot)" in s)
    dropped = (after_grasp - {"(in object1 robot)", "(grasped robot)", "(opened left-drawer)"}) | {"(at object1 desk)"}
    new = service.plan(dropped)
    actions = [s.action for s in new.steps]
    assert "grasp-from-desk" in actions and "open-left-drawer" in actions
    assert new.length <= plan.length  # at worst, the rearrangement again from its start
    assert service.satisfies_goal(new.states[-1])


def test_validation_rejects_an_invalid_plan(domain_path: Path) -> None:
    service = PlanningService(domain_path, Path("goals/rearrange.pddl"))
    with pytest.raises(RuntimeError, match="not applicable"):
        service.validate(service.initial_state, [Step("grasp-from-left-drawer", ("robot", "object2"))])
    with pytest.raises(RuntimeError, match="goal does not hold"):
        service.validate(service.initial_state, [Step("open-left-drawer", ("robot",))])


@pytest.mark.parametrize("planner", PLANNERS)
@pytest.mark.parametrize("case", UNSOLVABLE, ids=lambda c: c.name)
def test_unsolvable(case: Case, planner: str, domain_path: Path, tmp_path: Path) -> None:
    service = PlanningService(domain_path, case.write(tmp_path), planner=planner)
    with pytest.raises(Unsolvable) as info:
        service.plan()
    assert info.value.unreachable == case.unreachable
    assert "unsolvable" in str(info.value)


def test_unknown_state_atom(domain_path: Path) -> None:
    service = PlanningService(domain_path, Path("goals/rearrange.pddl"))
    with pytest.raises(BadInput, match="object9"):
        service.plan({"(at object9 desk)"})


@pytest.mark.parametrize("planner", PLANNERS)
def test_time_limit_holds(planner: str, domain_path: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    path = tmp_path / "big.pddl"
    path.write_text(big_problem())
    service = PlanningService(domain_path.resolve(), path, planner=planner)
    cwd = tmp_path / "cwd"
    cwd.mkdir()
    monkeypatch.chdir(cwd)
    t0 = time.perf_counter()
    with pytest.raises(PlannerTimeout):
        service.plan(timeout_s=0.2)
    # Generous: the point is that the search stops, not how fast.
    assert time.perf_counter() - t0 < 5.0
    assert not list(cwd.iterdir()), "a stopped search leaves no scratch file (fast-downward's output.sas) behind"
