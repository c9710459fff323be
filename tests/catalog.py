"""A catalog of planning problems with known optimal plan lengths.

Reused by the planner, validator and CLI tests (and later by the executive's). Each entry is a
problem text over domain/ember.pddl; ``optimal`` is the length of a shortest plan (K*), ``unique``
the number of distinct skills in it (K) where it is fixed, and None marks an unsolvable goal.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
DOMAIN = ROOT / "domain" / "ember.pddl"

CLOSED = "(not (opened left-drawer)) (not (opened right-drawer)) (not (opened cabinet))"


@dataclass(frozen=True)
class Case:
    name: str
    text: str
    optimal: int | None
    unique: int | None = None
    unreachable: tuple[str, ...] = ()

    def write(self, directory: Path) -> Path:
        path = directory / f"{self.name}.pddl"
        path.write_text(self.text)
        return path


def problem(name: str, objects: str, init: str, goal: str) -> str:
    return f"""(define (problem {name}) (:domain ember)
  (:objects robot - robot {objects})
  (:init {init})
  (:goal (and {goal})))
"""


def shipped(name: str) -> str:
    return (ROOT / "goals" / f"{name}.pddl").read_text()


CATALOG: tuple[Case, ...] = (
    # The paper's three tasks (Table 2): K* and K.
    Case("organize-desk", shipped("organize-desk"), optimal=8, unique=4),
    Case("organize-markers", shipped("organize-markers"), optimal=10, unique=7),
    Case("rearrange", shipped("rearrange"), optimal=12, unique=12),
    # Small cases whose optimum is plain by hand.
    Case("already-there", problem("already-there", "object1 - item", "(at object1 desk)", "(at object1 desk)"), 0, 0),
    Case("open-cabinet", problem("open-cabinet", "", "", "(opened cabinet)"), 1, 1),
    Case("close-drawer", problem("close-drawer", "", "(opened right-drawer)", "(not (opened right-drawer))"), 1, 1),
    Case("desk-to-desk-hold", problem("hold", "object1 - item", "(at object1 desk)", "(in object1 robot)"), 1, 1),
    Case(
        "must-put-down-first",  # the gripper is full, and a drawer must be opened
        problem(
            "put-down",
            "object1 object2 - item",
            "(in object1 robot) (grasped robot) (at object2 desk)",
            f"(at object2 left-drawer) {CLOSED}",
        ),
        optimal=5,  # place-on-desk o1, open-left, grasp o2, place-in-left o2, close-left
    ),
    Case(
        "one-marker",
        problem("one-marker", "marker1 - marker", "(at marker1 desk)", f"(inserted marker1) {CLOSED}"),
        optimal=4,
        unique=4,
    ),
    Case(
        "marker-in-cabinet",  # a marker is an item: any place skill applies to it
        problem("marker-in-cabinet", "marker1 - marker", "(at marker1 right-drawer)", f"(at marker1 cabinet) {CLOSED}"),
        optimal=6,
        unique=6,  # open-right, open-cabinet, grasp, place, close-right, close-cabinet
    ),
    # Unsolvable: an atom no skill can ever make true from here ...
    Case(
        "nowhere-marker",
        problem("nowhere-marker", "marker1 - marker", "", "(inserted marker1)"),
        optimal=None,
        unreachable=("(inserted marker1)",),
    ),
    # ... and atoms each reachable alone but not together (an inserted marker stays inserted).
    Case(
        "inserted-and-on-desk",
        problem(
            "inserted-and-on-desk", "marker1 - marker", "(at marker1 desk)", "(inserted marker1) (at marker1 desk)"
        ),
        optimal=None,
    ),
)

SOLVABLE = tuple(c for c in CATALOG if c.optimal is not None)
UNSOLVABLE = tuple(c for c in CATALOG if c.optimal is None)


def big_problem(items: int = 40) -> str:
    """A problem no planner here solves within a small time limit.

    fast-downward solved the 14-item one in about 0.3 s, sometimes inside a 0.2 s limit: 40.
    """
    names = " ".join(f"object{i}" for i in range(1, items + 1))
    init = " ".join(f"(at object{i} desk)" for i in range(1, items + 1))
    goal = " ".join(f"(at object{i} {'cabinet' if i % 2 else 'right-drawer'})" for i in range(1, items + 1))
    return problem("big", f"{names} - item", init, f"{goal} {CLOSED}")
