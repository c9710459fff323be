"""A grounded STRIPS task as bit sets, searched breadth-first under a deadline.

pyperplan grounds the problem (every action over every type-correct tuple of objects) into
operators with precondition, add and delete sets of facts. Here each fact is one bit of a Python
integer, so applying an operator is ``(state & ~delete) | add`` and testing it is one AND. The
grounding is done once per problem; replanning from a new initial state only encodes that state.

Breadth-first search returns a shortest plan (every skill costs one step, as in the paper's
K*), and checks its deadline every few hundred expansions, so a time limit really holds.
"""

from __future__ import annotations

import time
from collections.abc import Iterable
from dataclasses import dataclass

#: Facts ``(not_P args)`` stand for ``(not (P args))``: unified-planning's negative-conditions
#: compiler introduces them so that pyperplan, which takes positive conditions only, can search.
NEGATED_PREFIX = "not_"
_CHECK_EVERY = 256


class SearchTimeout(Exception):
    """The deadline passed before the search proved a plan or its absence."""


@dataclass(frozen=True)
class Operator:
    """A ground action: ``name`` is ``(action arg...)``; masks are fact bit sets."""

    name: str
    pre: int
    add: int
    delete: int


class GroundTask:
    """Operators and facts of one grounded problem, with the goal as a bit mask."""

    def __init__(
        self, facts: Iterable[str], operators: Iterable[tuple[str, set[str], set[str], set[str]]], goal: Iterable[str]
    ) -> None:
        self.facts: tuple[str, ...] = tuple(sorted(facts))
        self.bit: dict[str, int] = {f: 1 << i for i, f in enumerate(self.facts)}
        # Sorted by name: the grounder's sets iterate in a per-process hash order, and the search
        # must return the same plan for the same problem in every process.
        self.operators: tuple[Operator, ...] = tuple(
            Operator(name, self.mask(pre), self.mask(add), self.mask(delete))
            for name, pre, add, delete in sorted(operators, key=lambda op: op[0])
        )
        self.goal = self.mask(goal)
        # (bit of "(not_P x)", "(P x)"): the compiled complement facts to derive from a state.
        self._complements = tuple(
            (self.bit[f], "(" + f[1 + len(NEGATED_PREFIX) :]) for f in self.facts if f.startswith("(" + NEGATED_PREFIX)
        )

    def mask(self, facts: Iterable[str]) -> int:
        m = 0
        for f in facts:
            m |= self.bit[f]
        return m

    def encode(self, true_atoms: Iterable[str]) -> int:
        """Bit set of a closed-world state given by its true atoms (complement facts derived)."""
        true = set(true_atoms)
        state = 0
        for atom in true:
            state |= self.bit.get(atom, 0)
        for bit, atom in self._complements:
            if atom not in true:
                state |= bit
        return state

    def search(self, start: int, deadline: float) -> list[Operator] | None:
        """A shortest operator sequence from ``start`` to the goal, or None if there is none.

        Raises:
            SearchTimeout: when ``time.perf_counter()`` passes ``deadline`` first.

        """
        goal = self.goal
        if start & goal == goal:
            return []
        parent: dict[int, tuple[int, Operator] | None] = {start: None}
        frontier = [start]
        expanded = 0
        ops = self.operators
        while frontier:
            next_frontier: list[int] = []
            for state in frontier:
                expanded += 1
                if expanded % _CHECK_EVERY == 0 and time.perf_counter() > deadline:
                    raise SearchTimeout
                for op in ops:
                    if state & op.pre != op.pre:
                        continue
                    succ = (state & ~op.delete) | op.add
                    if succ in parent:
                        continue
                    parent[succ] = (state, op)
                    if succ & goal == goal:
                        return self._trace(parent, succ)
                    next_frontier.append(succ)
            frontier = next_frontier
        return None

    @staticmethod
    def _trace(parent: dict[int, tuple[int, Operator] | None], state: int) -> list[Operator]:
        plan: list[Operator] = []
        link = parent[state]
        while link is not None:
            state, op = link
            plan.append(op)
            link = parent[state]
        return plan[::-1]

    def unreachable_goals(self, start: int) -> list[str]:
        """Goal facts unreachable even when deletes are ignored (a proof of unsolvability)."""
        reached, changed = start, True
        while changed:
            changed = False
            for op in self.operators:
                if reached & op.pre == op.pre and reached | op.add != reached:
                    reached |= op.add
                    changed = True
        return [f for f in self.facts if self.goal & self.bit[f] and not reached & self.bit[f]]


def readable(fact: str) -> str:
    """``(not_opened cabinet)`` as the goal literal it stands for, ``(not (opened cabinet))``."""
    if fact.startswith("(" + NEGATED_PREFIX):
        return "(not (" + fact[1 + len(NEGATED_PREFIX) :] + ")"
    return fact
