"""domain/ember.pddl carries the paper's symbols exactly, with the pre- and post-conditions it states."""

from __future__ import annotations

from pathlib import Path

import pytest

from ember_tamp.planning.domain import DomainSpec, Literal, load_domain

LOCATIONS = ("desk", "left-drawer", "right-drawer", "cabinet")
CONTAINERS = {"left-drawer": "left-drawer", "right-drawer": "right-drawer", "cabinet": "cabinet"}


@pytest.fixture(scope="module")
def domain(domain_path: Path) -> DomainSpec:
    return load_domain(domain_path)


def test_names(domain: DomainSpec) -> None:
    assert domain.name == "ember"
    assert domain.requirements == {":strips", ":typing", ":negative-preconditions"}
    assert domain.types == {"object": None, "robot": "object", "location": "object", "item": "object", "marker": "item"}
    assert domain.constants == dict.fromkeys(LOCATIONS, "location")
    assert {n: p.types for n, p in domain.predicates.items()} == {
        "grasped": ("robot",),
        "at": ("item", "location"),
        "opened": ("location",),
        "in": ("item", "robot"),
        "inserted": ("marker",),
    }


def test_fourteen_actions(domain: DomainSpec) -> None:
    expected = {
        **{f"grasp-from-{n}": ("robot", "item") for n in ("desk", "left-drawer", "right-drawer")},
        **{f"place-{n}": ("robot", "item") for n in ("on-desk", "in-cabinet", "in-left-drawer", "in-right-drawer")},
        **{f"{verb}-{n}": ("robot",) for verb in ("open", "close") for n in ("left-drawer", "right-drawer", "cabinet")},
        "insert-marker": ("robot", "marker"),
    }
    assert {a.name: tuple(t for _, t in a.params) for a in domain.actions.values()} == expected


def lits(*items: tuple[str, tuple[str, ...], bool]) -> set[Literal]:
    return {Literal(p, a, pos) for p, a, pos in items}


@pytest.mark.parametrize("loc", CONTAINERS)
def test_open_and_close(domain: DomainSpec, loc: str) -> None:
    empty = ("grasped", ("?r",), False)
    opened = domain.actions[f"open-{loc}"]
    assert set(opened.preconditions) == lits(("opened", (loc,), False), empty)
    assert set(opened.effects) == lits(("opened", (loc,), True))
    closed = domain.actions[f"close-{loc}"]
    assert set(closed.preconditions) == lits(("opened", (loc,), True), empty)
    assert set(closed.effects) == lits(("opened", (loc,), False))


@pytest.mark.parametrize("loc", ("desk", "left-drawer", "right-drawer"))
def test_grasp(domain: DomainSpec, loc: str) -> None:
    action = domain.actions[f"grasp-from-{loc}"]
    pre = lits(("at", ("?o", loc), True), ("grasped", ("?r",), False))
    if loc != "desk":  # the desk is always reachable
        pre |= lits(("opened", (loc,), True))
    assert set(action.preconditions) == pre
    assert set(action.effects) == lits(
        ("in", ("?o", "?r"), True), ("grasped", ("?r",), True), ("at", ("?o", loc), False)
    )


@pytest.mark.parametrize(
    "name,loc",
    [
        ("place-on-desk", "desk"),
        ("place-in-cabinet", "cabinet"),
        ("place-in-left-drawer", "left-drawer"),
        ("place-in-right-drawer", "right-drawer"),
    ],
)
def test_place(domain: DomainSpec, name: str, loc: str) -> None:
    action = domain.actions[name]
    pre = lits(("in", ("?o", "?r"), True))
    if loc != "desk":
        pre |= lits(("opened", (loc,), True))
    assert set(action.preconditions) == pre
    assert set(action.effects) == lits(
        ("at", ("?o", loc), True), ("in", ("?o", "?r"), False), ("grasped", ("?r",), False)
    )


def test_insert_marker(domain: DomainSpec) -> None:
    action = domain.actions["insert-marker"]
    assert set(action.preconditions) == lits(("in", ("?m", "?r"), True), ("opened", ("left-drawer",), True))
    assert set(action.effects) == lits(
        ("inserted", ("?m",), True), ("in", ("?m", "?r"), False), ("grasped", ("?r",), False)
    )


def test_every_action_and_predicate_is_commented(domain_path: Path) -> None:
    lines = domain_path.read_text().splitlines()
    for i, line in enumerate(lines):
        stripped = line.strip()
        if stripped.startswith("(:action"):
            assert lines[i - 1].strip().startswith(";") and "Table 1" in "".join(lines[i - 3 : i]), stripped
        if stripped.startswith("(") and stripped.split()[0].strip("(") in {"grasped", "at", "opened", "in", "inserted"}:
            assert "Classifier" in "".join(lines[i - 3 : i]), stripped
