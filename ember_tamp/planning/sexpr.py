"""PDDL text to s-expressions that remember where they came from.

unified-planning's reader is the parser that planning uses; this small reader exists so that
bad input gets a message with a file and a line (an unbalanced parenthesis, an unknown symbol)
before unified-planning sees it, and so that listing a domain's symbols needs no solver import.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from ember_tamp.errors import BadInput, Problem, nearest_file


@dataclass(frozen=True)
class Atom:
    """A symbol and the line it is on."""

    text: str
    line: int

    def __str__(self) -> str:
        return self.text


@dataclass(frozen=True)
class SList:
    """A parenthesised list of atoms and lists, and the line of its opening parenthesis."""

    items: tuple[Atom | SList, ...]
    line: int

    @property
    def head(self) -> str | None:
        """The first symbol, lower-cased (PDDL is case-insensitive), or None."""
        first = self.items[0] if self.items else None
        return first.text.lower() if isinstance(first, Atom) else None

    def __str__(self) -> str:
        return "(" + " ".join(str(i) for i in self.items) + ")"


SExpr = Atom | SList


def read_text(path: Path, what: str, *near: Path) -> str:
    """The text of a PDDL file, or BadInput saying why it is missing, empty or not text.

    A missing file's message names the nearest file beside it or in the folders ``near``.
    """
    if not path.exists():
        raise BadInput(Problem(f"no such {what} file", path, hint=nearest_file(path, *near)))
    if path.is_dir():
        raise BadInput(Problem(f"expected a {what} file, found a directory", path))
    data = path.read_bytes()
    if not data.strip():
        raise BadInput(Problem(f"the {what} file is empty", path))
    if b"\x00" in data:
        raise BadInput(Problem(f"not a text file: expected a PDDL {what}", path))
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as e:
        line = data[: e.start].count(b"\n") + 1
        raise BadInput(Problem(f"not UTF-8 text: expected a PDDL {what}", path, line)) from None


def parse(text: str, path: Path | None = None) -> SList:
    """Parse one top-level s-expression, with ``;`` comments; raise BadInput on bad nesting."""
    stack: list[tuple[int, list[SExpr]]] = []
    top: list[SExpr] = []
    closed_at: int | None = None  # the line where the first top-level form closed
    for lineno, raw in enumerate(text.splitlines(), start=1):
        line = raw.split(";", 1)[0]
        for token in line.replace("(", " ( ").replace(")", " ) ").split():
            if closed_at is not None and not stack:
                raise BadInput(
                    Problem(
                        f"unbalanced parentheses: a ')' on this line closes the whole definition, "
                        f"but more follows on line {lineno}",
                        path,
                        closed_at,
                    )
                )
            if token == "(":
                stack.append((lineno, []))
            elif token == ")":
                if not stack:
                    raise BadInput(Problem("unbalanced parentheses: this ')' closes nothing", path, lineno))
                opened, items = stack.pop()
                node = SList(tuple(items), opened)
                (stack[-1][1] if stack else top).append(node)
                if not stack:
                    closed_at = lineno
            elif stack:
                stack[-1][1].append(Atom(token, lineno))
            else:
                raise BadInput(Problem(f"expected '(' but found {token!r} outside any list", path, lineno))
    if stack:
        opened = stack[-1][0]
        raise BadInput(
            Problem(
                f"unbalanced parentheses: the '(' opened here is never closed ({len(stack)} missing ')')", path, opened
            )
        )
    if not top or not isinstance(top[0], SList):
        raise BadInput(Problem("no PDDL definition found", path))
    return top[0]


def read(path: Path, what: str, *near: Path) -> SList:
    """Read and parse a PDDL file (``near``: as in ``read_text``)."""
    return parse(read_text(path, what, *near), path)


def typed_list(items: tuple[SExpr, ...], path: Path | None) -> list[tuple[Atom, str]]:
    """A PDDL typed list ``a b - t c - u d`` as (name, type) pairs; untyped names get ``object``."""
    out: list[tuple[Atom, str]] = []
    pending: list[Atom] = []
    i = 0
    while i < len(items):
        item = items[i]
        if not isinstance(item, Atom):
            raise BadInput(Problem(f"expected a name, found the list {item}", path, item.line))
        if item.text == "-":
            if i + 1 >= len(items) or not isinstance(items[i + 1], Atom):
                raise BadInput(Problem("expected a type name after '-'", path, item.line))
            type_name = items[i + 1].text.lower()  # type: ignore[union-attr]
            out.extend((p, type_name) for p in pending)
            pending = []
            i += 2
            continue
        pending.append(item)
        i += 1
    out.extend((p, "object") for p in pending)
    return out
