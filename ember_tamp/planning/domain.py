"""The symbolic model of a STRIPS domain, read from its PDDL file without any solver.

A predicate is a name and typed parameters; an action is a name, typed parameters, and
precondition and effect literals. Everything else in ember-tamp that names a predicate or an
action (the grounding registry, the skill registry, problem files) is checked against a
:class:`DomainSpec` read from ``domain/ember.pddl``: nothing repeats those names by hand.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

from ember_tamp import paths
from ember_tamp.errors import BadInput, Problem, closest
from ember_tamp.planning import sexpr
from ember_tamp.planning.sexpr import Atom, SExpr, SList

SUPPORTED_REQUIREMENTS = frozenset({":strips", ":typing", ":negative-preconditions"})


@dataclass(frozen=True)
class Predicate:
    """A predicate: ``(at ?o - item ?l - location)`` has params (("?o", "item"), ("?l", "location"))."""

    name: str
    params: tuple[tuple[str, str], ...]

    @property
    def arity(self) -> int:
        return len(self.params)

    @property
    def types(self) -> tuple[str, ...]:
        return tuple(t for _, t in self.params)


@dataclass(frozen=True)
class Literal:
    """A possibly negated atom over parameters (``?o``) or constants (``desk``)."""

    predicate: str
    args: tuple[str, ...]
    positive: bool = True

    def __str__(self) -> str:
        atom = f"({' '.join((self.predicate, *self.args))})"
        return atom if self.positive else f"(not {atom})"


@dataclass(frozen=True)
class ActionSchema:
    """A lifted action: one learned skill of EMBER."""

    name: str
    params: tuple[tuple[str, str], ...]
    preconditions: tuple[Literal, ...]
    effects: tuple[Literal, ...]

    @property
    def arity(self) -> int:
        return len(self.params)

    @property
    def add_effects(self) -> tuple[Literal, ...]:
        return tuple(e for e in self.effects if e.positive)


@dataclass(frozen=True)
class DomainSpec:
    """Types, constants, predicates and actions of one PDDL domain file."""

    name: str
    path: Path | None
    requirements: frozenset[str]
    types: dict[str, str | None]  # type -> parent (None for the root ``object``)
    constants: dict[str, str]  # constant -> type
    predicates: dict[str, Predicate]
    actions: dict[str, ActionSchema]
    sha256: str

    def is_subtype(self, t: str, of: str) -> bool:
        """Whether type ``t`` is ``of`` or one of its descendants."""
        return _is_subtype(self.types, t, of)

    @cached_property
    def predicate_names(self) -> tuple[str, ...]:
        return tuple(self.predicates)

    @cached_property
    def action_names(self) -> tuple[str, ...]:
        return tuple(self.actions)


def _literals(expr: SExpr, path: Path | None, what: str) -> list[tuple[Literal, int]]:
    """Flatten a conjunction of (possibly negated) atoms; anything richer is refused."""
    if isinstance(expr, Atom):
        raise BadInput(Problem(f"expected a {what} formula, found {expr.text!r}", path, expr.line))
    head = expr.head
    if head is None and not expr.items:
        return []
    if head == "and":
        out: list[tuple[Literal, int]] = []
        for sub in expr.items[1:]:
            out.extend(_literals(sub, path, what))
        return out
    if head == "not":
        if len(expr.items) != 2 or not isinstance(expr.items[1], SList):
            raise BadInput(Problem("expected (not (predicate args...))", path, expr.line))
        ((lit, line),) = _literals(expr.items[1], path, what)
        if not lit.positive:
            raise BadInput(Problem("a double negation is not STRIPS", path, expr.line))
        return [(Literal(lit.predicate, lit.args, positive=False), line)]
    if head in {"or", "imply", "forall", "exists", "when", "="}:
        raise BadInput(Problem(f"({head} ...) is outside the STRIPS fragment this domain declares", path, expr.line))
    args = []
    for item in expr.items[1:]:
        if not isinstance(item, Atom):
            raise BadInput(Problem(f"expected an argument name, found the list {item}", path, item.line))
        args.append(item.text.lower())
    assert head is not None
    return [(Literal(head, tuple(args)), expr.line)]


def load_domain(path: Path) -> DomainSpec:
    """Read a domain file; raise BadInput listing every inconsistency found in it."""
    text = sexpr.read_text(path, "domain", paths.DOMAIN.parent)
    tree = sexpr.parse(text, path)
    problems: list[Problem] = []
    if tree.head != "define" or len(tree.items) < 2:
        raise BadInput(Problem("expected (define (domain NAME) ...)", path, tree.line))
    header = tree.items[1]
    if not (isinstance(header, SList) and header.head == "domain" and len(header.items) == 2):
        what = "problem file" if isinstance(header, SList) and header.head == "problem" else "domain"
        raise BadInput(Problem(f"expected (domain NAME) here: this is a {what}, not a domain", path, tree.line))
    name = str(header.items[1]).lower()

    requirements: set[str] = set()
    types: dict[str, str | None] = {"object": None}
    constants: dict[str, str] = {}
    predicates: dict[str, Predicate] = {}
    raw_actions: list[SList] = []
    for section in tree.items[2:]:
        if not isinstance(section, SList) or section.head is None:
            problems.append(Problem(f"expected a (:section ...), found {section}", path, section.line))
            continue
        head, body = section.head, section.items[1:]
        if head == ":requirements":
            requirements = {str(b).lower() for b in body}
            for r in sorted(requirements - SUPPORTED_REQUIREMENTS):
                problems.append(Problem(f"unsupported requirement {r}", path, section.line))
        elif head == ":types":
            for atom, base in sexpr.typed_list(body, path):
                types[atom.text.lower()] = base
        elif head == ":constants":
            for atom, t in sexpr.typed_list(body, path):
                constants[atom.text.lower()] = t
        elif head == ":predicates":
            for p in body:
                if not isinstance(p, SList) or p.head is None:
                    problems.append(Problem(f"expected (predicate ?arg - type ...), found {p}", path, p.line))
                    continue
                params = tuple((a.text.lower(), t) for a, t in sexpr.typed_list(p.items[1:], path))
                predicates[p.head] = Predicate(p.head, params)
        elif head == ":action":
            raw_actions.append(section)
        else:
            problems.append(Problem(f"unknown domain section {head}", path, section.line))

    for child, parent in list(types.items()):
        if parent is not None and parent not in types:
            problems.append(Problem(f"type {child!r} derives from unknown type {parent!r}", path, tree.line))
    for declared in predicates.values():
        for _, t in declared.params:
            if t not in types:
                problems.append(
                    Problem(f"predicate {declared.name} uses unknown type {t!r}", path, tree.line, closest(t, types))
                )

    actions: dict[str, ActionSchema] = {}
    for section in raw_actions:
        read = _read_action(section, path, problems)
        if read is None:
            continue
        schema, used = read
        actions[schema.name] = schema
        variables = dict(schema.params)
        for lit, line in used:
            pred = predicates.get(lit.predicate)
            if pred is None:
                problems.append(
                    Problem(
                        f"action {schema.name} uses unknown predicate {lit.predicate!r}",
                        path,
                        line,
                        closest(lit.predicate, predicates),
                    )
                )
                continue
            if len(lit.args) != pred.arity:
                problems.append(
                    Problem(f"{lit} has {len(lit.args)} arguments; {pred.name} takes {pred.arity}", path, line)
                )
                continue
            for arg, want in zip(lit.args, pred.types, strict=True):
                have = variables.get(arg) if arg.startswith("?") else constants.get(arg)
                if have is None:
                    problems.append(
                        Problem(
                            f"{lit}: unknown {'parameter' if arg.startswith('?') else 'constant'} {arg!r}",
                            path,
                            line,
                            closest(arg, [*variables, *constants]),
                        )
                    )
                elif not _is_subtype(types, have, want):
                    problems.append(Problem(f"{lit}: {arg} is a {have}, {pred.name} expects a {want}", path, line))
    if problems:
        raise BadInput(problems)
    return DomainSpec(
        name=name,
        path=path,
        requirements=frozenset(requirements),
        types=types,
        constants=constants,
        predicates=predicates,
        actions=actions,
        sha256=hashlib.sha256(text.encode()).hexdigest(),
    )


def _is_subtype(types: dict[str, str | None], t: str, of: str) -> bool:
    seen: str | None = t
    while seen is not None:
        if seen == of:
            return True
        seen = types.get(seen)
    return False


def _read_action(
    section: SList, path: Path | None, problems: list[Problem]
) -> tuple[ActionSchema, list[tuple[Literal, int]]] | None:
    items = section.items
    if len(items) < 2 or not isinstance(items[1], Atom):
        problems.append(Problem("expected (:action NAME :parameters (...) ...)", path, section.line))
        return None
    name = items[1].text.lower()
    fields: dict[str, SExpr] = {}
    rest = items[2:]
    for key, value in zip(rest[::2], rest[1::2], strict=False):
        if not isinstance(key, Atom) or not key.text.startswith(":"):
            problems.append(Problem(f"action {name}: expected :parameters, :precondition or :effect", path, key.line))
            return None
        fields[key.text.lower()] = value
    params_expr = fields.get(":parameters", SList((), section.line))
    if not isinstance(params_expr, SList):
        problems.append(Problem(f"action {name}: :parameters must be a list", path, params_expr.line))
        return None
    params = tuple((a.text.lower(), t) for a, t in sexpr.typed_list(params_expr.items, path))
    try:
        pre = _literals(fields.get(":precondition", SList((), section.line)), path, "precondition")
        eff = _literals(fields.get(":effect", SList((), section.line)), path, "effect")
    except BadInput as e:
        problems.extend(e.problems)
        return None
    schema = ActionSchema(name, params, tuple(lit for lit, _ in pre), tuple(lit for lit, _ in eff))
    return schema, pre + eff
