"""Errors a person can act on, each with the exit code the CLI documents.

Ordinary outcomes (a skill that failed, a goal that cannot be reached) are results, not
exceptions; what is raised here is bad input or a planner that gave up. Every error names the
file and line where it can, what was expected, and the closest valid choice.
"""

from __future__ import annotations

import difflib
from collections.abc import Iterable
from dataclasses import dataclass
from enum import IntEnum
from pathlib import Path


class ExitCode(IntEnum):
    """Exit codes of the ``ember-tamp`` command (also listed in the README)."""

    OK = 0
    INTERNAL = 1
    BAD_INPUT = 2
    UNSOLVABLE = 3
    TIMEOUT = 4


def closest(word: str, choices: Iterable[str]) -> str | None:
    """The valid choice nearest to ``word``, or None when nothing is close."""
    found = difflib.get_close_matches(word, list(choices), n=1, cutoff=0.5)
    return found[0] if found else None


def nearest_file(path: Path, *folders: Path) -> str | None:
    """The existing file nearest in name to a missing ``path``, looked for beside it and in ``folders``.

    Files with ``path``'s suffix (any suffix when it has none) are compared by stem, so
    ``organize-desk`` and ``goals/organise-desk.pddl`` both find ``goals/organize-desk.pddl``;
    failing that, a file of the same stem with another suffix (``ember.safetensor``). The
    answer is written as the folder was given, or relative to the working directory.
    """
    alike: dict[str, str] = {}
    same_stem: list[str] = []
    for folder in (path.parent, *folders):
        if not folder.is_dir():
            continue
        shown = _shown(folder)
        for f in sorted(folder.iterdir()):
            if not (f.is_file() and f.suffix):
                continue
            if not path.suffix or f.suffix == path.suffix:
                alike.setdefault(f.stem, str(shown / f.name))
            elif f.stem == path.stem:
                same_stem.append(str(shown / f.name))
    stem = closest(path.stem, alike)
    if stem is not None:
        return alike[stem]
    return same_stem[0] if same_stem else None


def _shown(folder: Path) -> Path:
    """``folder`` as given if relative; if absolute, relative to the working directory when under it."""
    cwd, resolved = Path.cwd().resolve(), folder.resolve()
    return resolved.relative_to(cwd) if folder.is_absolute() and resolved.is_relative_to(cwd) else folder


@dataclass(frozen=True)
class Problem:
    """One thing wrong with an input: where, what, and what would have been valid."""

    message: str
    path: Path | None = None
    line: int | None = None
    hint: str | None = None

    def __str__(self) -> str:
        where = ""
        if self.path is not None:
            where = f"{self.path}:{self.line}: " if self.line is not None else f"{self.path}: "
        hint = f" (did you mean {self.hint!r}?)" if self.hint else ""
        return f"{where}{self.message}{hint}"


class EmberError(Exception):
    """Base of the errors the CLI turns into a message and an exit code."""

    exit_code: ExitCode = ExitCode.INTERNAL


class BadInput(EmberError):
    """An input file or argument is not what was expected. Holds every problem found."""

    exit_code = ExitCode.BAD_INPUT

    def __init__(self, problems: Problem | Iterable[Problem]) -> None:
        self.problems: tuple[Problem, ...] = (problems,) if isinstance(problems, Problem) else tuple(problems)
        super().__init__("\n".join(str(p) for p in self.problems))


class Unsolvable(EmberError):
    """The goal cannot be reached from the initial state.

    Attributes:
        unreachable: goal atoms that are unreachable even when deletes are ignored; empty when
            every goal atom is reachable on its own and only their conjunction is not.

    """

    exit_code = ExitCode.UNSOLVABLE

    def __init__(self, problem: str, unreachable: Iterable[str] = ()) -> None:
        self.unreachable = tuple(unreachable)
        if self.unreachable:
            why = "these goal atoms can never be reached: " + ", ".join(self.unreachable)
        else:
            why = "every goal atom is reachable on its own, but not all of them together"
        super().__init__(f"{problem}: unsolvable: {why}")


class PlannerTimeout(EmberError):
    """The planner ran out of its time limit before it proved a plan or its absence."""

    exit_code = ExitCode.TIMEOUT

    def __init__(self, problem: str, limit_s: float) -> None:
        self.limit_s = limit_s
        super().__init__(f"{problem}: the planner found no plan within its time limit of {limit_s:g} s")
