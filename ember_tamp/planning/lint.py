"""Hold a problem file against its domain, and report every mistake at once.

unified-planning accepts some problems silently that are wrong for ember-tamp (a problem whose
``(:domain ...)`` names another domain) and reports others without a line number. This check
runs first and names the file, the line, what was expected and the closest valid choice.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from ember_tamp import paths
from ember_tamp.errors import BadInput, Problem, closest
from ember_tamp.planning import sexpr
from ember_tamp.planning.domain import DomainSpec, Literal
from ember_tamp.planning.sexpr import Atom, SList


@dataclass(frozen=True)
class ProblemSpec:
    """A checked problem: its objects (constants included), initial atoms and goal literals."""

    name: str
    path: Path | None
    objects: dict[str, str]
    init: frozenset[str]
    goal: tuple[Literal, ...]


def load_problem(path: Path, domain: DomainSpec) -> ProblemSpec:
    """Read and check a problem file; raise BadInput naming every problem in it."""
    tree = sexpr.read(path, "problem", paths.GOALS)
    problems: list[Problem] = []
    if tree.head != "define" or len(tree.items) < 2:
        raise BadInput(Problem("expected (define (problem NAME) ...)", path, tree.line))
    header = tree.items[1]
    if not (isinstance(header, SList) and header.head == "problem" and len(header.items) == 2):
        what = "domain file" if isinstance(header, SList) and header.head == "domain" else "problem"
        raise BadInput(Problem(f"expected (problem NAME) here: this is a {what}, not a problem", path, tree.line))
    name = str(header.items[1]).lower()

    sections: dict[str, SList] = {}
    for section in tree.items[2:]:
        if not isinstance(section, SList) or section.head is None:
            problems.append(Problem(f"expected a (:section ...), found {section}", path, section.line))
            continue
        if section.head not in {":domain", ":objects", ":init", ":goal", ":requirements"}:
            problems.append(
                Problem(
                    f"unknown problem section {section.head}",
                    path,
                    section.line,
                    closest(section.head, [":domain", ":objects", ":init", ":goal"]),
                )
            )
        sections[section.head] = section

    dom = sections.get(":domain")
    if dom is None:
        problems.append(Problem(f"missing (:domain {domain.name})", path, tree.line))
    elif len(dom.items) != 2 or str(dom.items[1]).lower() != domain.name:
        got = " ".join(str(i) for i in dom.items[1:])
        problems.append(
            Problem(f"the problem is for domain {got!r}, but the domain file defines {domain.name!r}", path, dom.line)
        )

    objects: dict[str, str] = dict(domain.constants)
    if ":objects" in sections:
        for atom, t in sexpr.typed_list(sections[":objects"].items[1:], path):
            if t not in domain.types:
                problems.append(
                    Problem(f"object {atom.text}: unknown type {t!r}", path, atom.line, closest(t, domain.types))
                )
            objects[atom.text.lower()] = t

    init: set[str] = set()
    for item in sections[":init"].items[1:] if ":init" in sections else ():
        if not isinstance(item, SList):
            problems.append(Problem(f"expected an atom (predicate args...), found {item}", path, item.line))
            continue
        if item.head == "not":
            problems.append(
                Problem("the initial state lists true atoms only (closed world): drop the (not ...)", path, item.line)
            )
            continue
        lit = _check_atom(item, domain, objects, path, problems)
        if lit is not None:
            init.add(str(lit))

    goal: list[Literal] = []
    goal_expr = sections.get(":goal")
    if goal_expr is None or len(goal_expr.items) != 2:
        problems.append(
            Problem("expected one goal formula: (:goal (and ...))", path, goal_expr.line if goal_expr else tree.line)
        )
    else:
        _goal_literals(goal_expr.items[1], domain, objects, path, problems, goal)
        if not goal and not problems:
            problems.append(
                Problem("the goal is empty: expected at least one atom in (:goal (and ...))", path, goal_expr.line)
            )
    if problems:
        raise BadInput(problems)
    return ProblemSpec(name, path, objects, frozenset(init), tuple(goal))


def _goal_literals(
    expr: sexpr.SExpr,
    domain: DomainSpec,
    objects: dict[str, str],
    path: Path,
    problems: list[Problem],
    out: list[Literal],
    positive: bool = True,
) -> None:
    if isinstance(expr, Atom):
        problems.append(Problem(f"expected a goal atom, found {expr.text!r}", path, expr.line))
        return
    if expr.head == "and" and positive:
        for sub in expr.items[1:]:
            _goal_literals(sub, domain, objects, path, problems, out)
    elif expr.head == "not" and positive:
        if len(expr.items) != 2:
            problems.append(Problem("expected (not (predicate args...))", path, expr.line))
            return
        _goal_literals(expr.items[1], domain, objects, path, problems, out, positive=False)
    elif expr.head in {"or", "imply", "forall", "exists", "and", "not"}:
        problems.append(
            Problem(
                f"({expr.head} ...) here is outside STRIPS goals: use a conjunction of atoms and negated atoms",
                path,
                expr.line,
            )
        )
    else:
        lit = _check_atom(expr, domain, objects, path, problems)
        if lit is not None:
            out.append(Literal(lit.predicate, lit.args, positive))


def _check_atom(
    item: SList, domain: DomainSpec, objects: dict[str, str], path: Path, problems: list[Problem]
) -> Literal | None:
    head = item.head
    if head is None:
        problems.append(Problem(f"expected (predicate args...), found {item}", path, item.line))
        return None
    pred = domain.predicates.get(head)
    if pred is None:
        problems.append(Problem(f"unknown predicate {head!r}", path, item.line, closest(head, domain.predicates)))
        return None
    args = [str(a).lower() for a in item.items[1:]]
    if len(args) != pred.arity:
        signature = " ".join(f"{v} - {t}" for v, t in pred.params)
        problems.append(
            Problem(f"{item} has {len(args)} argument(s); expected ({pred.name} {signature})", path, item.line)
        )
        return None
    ok = True
    for arg, want in zip(args, pred.types, strict=True):
        have = objects.get(arg)
        if have is None:
            problems.append(Problem(f"{item}: unknown object {arg!r}", path, item.line, closest(arg, objects)))
            ok = False
        elif not domain.is_subtype(have, want):
            problems.append(
                Problem(f"{item}: {arg} is a {have}, but {pred.name} expects a {want} there", path, item.line)
            )
            ok = False
    return Literal(pred.name, tuple(args)) if ok else None
