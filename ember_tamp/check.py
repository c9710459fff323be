"""Hold the domain against the registries, and report every mismatch at once.

``ember-tamp check`` (and the start of ``ground``) runs this: a predicate no classifier
grounds, an action no skill executes, a binding or skill naming a predicate, action or stage
the domain or the skills do not have, an arity or type mismatch, a skill naming an executor or
a scripted prelude there is not. Nothing here imports torch.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from ember_tamp import paths
from ember_tamp.errors import closest
from ember_tamp.execution.registry import PRELUDES, executor_names
from ember_tamp.grounding.registry import ANY, GROUNDING_YAML, Binding, effect_literals, load_registry
from ember_tamp.planning.domain import DomainSpec, load_domain
from ember_tamp.skillspec import SkillSources, SkillSpec, load_skills

ROBOT = "robot"  # the paper's entity name for the robot, used by every problem


@dataclass(frozen=True)
class Finding:
    """One mismatch: which registry, which name, what is wrong, the closest valid choice."""

    registry: str
    name: str
    problem: str
    hint: str | None = None


def check(
    domain_path: Path = paths.DOMAIN,
    grounding_path: Path = GROUNDING_YAML,
    skills: SkillSources = paths.SKILLS,
) -> tuple[DomainSpec, list[Finding]]:
    """The domain, and every mismatch between it, the grounding registry and the skills."""
    domain = load_domain(domain_path)
    bindings = load_registry(grounding_path)
    specs = load_skills(skills)
    found = check_grounding(domain, bindings, specs) + check_skills(domain, specs)
    return domain, found + check_stops(domain, bindings, specs) + check_executors(specs)


def check_grounding(domain: DomainSpec, bindings: list[Binding], skills: dict[str, SkillSpec]) -> list[Finding]:
    found: list[Finding] = []
    stages = {f"{s.name}/{st.name}" for s in skills.values() for st in s.stages}
    bound = set()
    for b in bindings:
        pred = domain.predicates.get(b.predicate)
        if pred is None:
            found.append(
                Finding(
                    "grounding",
                    b.atom,
                    f"binds predicate {b.predicate!r}, which the domain does not have",
                    closest(b.predicate, domain.predicates),
                )
            )
            continue
        bound.add(b.predicate)
        if len(b.args) != pred.arity:
            sig = " ".join(t for _, t in pred.params)
            found.append(
                Finding("grounding", b.atom, f"has {len(b.args)} argument(s); {pred.name} takes {pred.arity} ({sig})")
            )
            continue
        for arg, want in zip(b.args, pred.types, strict=True):
            if arg == ANY:
                continue
            have = domain.constants.get(arg, "robot" if arg == ROBOT else None)
            if have is None:
                found.append(
                    Finding(
                        "grounding",
                        b.atom,
                        f"argument {arg!r} is neither a constant of the domain nor '?'",
                        closest(arg, [*domain.constants, ROBOT]),
                    )
                )
            elif not domain.is_subtype(have, want):
                found.append(Finding("grounding", b.atom, f"argument {arg} is a {have}; {pred.name} expects a {want}"))
        for s in b.stages:
            if s not in stages:
                found.append(
                    Finding(
                        "grounding", b.atom, f"names stage {s!r}, which no skills/*.yaml defines", closest(s, stages)
                    )
                )
        if not b.stages and not b.entry_point:
            found.append(Finding("grounding", b.atom, "has neither stages nor an entry point"))
    for name in domain.predicates:
        if name not in bound:
            found.append(Finding("grounding", name, "predicate with no binding: no classifier tells whether it holds"))
    return found


def check_skills(domain: DomainSpec, skills: dict[str, SkillSpec]) -> list[Finding]:
    found: list[Finding] = []
    executed = set()
    for spec in skills.values():
        if spec.action not in domain.actions:
            found.append(
                Finding(
                    "skills",
                    spec.name,
                    f"executes action {spec.action!r}, which the domain does not have",
                    closest(spec.action, domain.actions),
                )
            )
        executed.add(spec.action)
    for name in domain.actions:
        if name not in executed:
            found.append(
                Finding("skills", name, "action with no skill: add skills/<name>.yaml (docs/adding-a-skill.md)")
            )
    return found


def check_stops(domain: DomainSpec, bindings: list[Binding], skills: dict[str, SkillSpec]) -> list[Finding]:
    """A skill that stops by the grounding (``mpc.stop_by: grounding``) needs bindings that read its effects."""
    found: list[Finding] = []
    for spec in skills.values():
        action = domain.actions.get(spec.action)
        if action is not None and spec.mpc.get("stop_by") == "grounding" and not effect_literals(action, bindings):
            found.append(
                Finding(
                    "skills",
                    spec.name,
                    f"stops by the grounding (mpc.stop_by), and no binding reads an effect of {spec.action}",
                    "stop_by: classifier",
                )
            )
    return found


def check_executors(skills: dict[str, SkillSpec]) -> list[Finding]:
    """A skill's YAML may name its executor and a scripted prelude; each must be one there is."""
    found: list[Finding] = []
    names = executor_names()
    for spec in skills.values():
        if spec.executor is not None and spec.executor not in names:
            found.append(
                Finding(
                    "skills",
                    spec.name,
                    f"names executor {spec.executor!r}, which is not registered",
                    closest(spec.executor, names),
                )
            )
        if spec.prelude is not None and spec.prelude not in PRELUDES:
            found.append(
                Finding(
                    "skills",
                    spec.name,
                    f"runs prelude {spec.prelude!r}, which is not a scripted controller",
                    closest(spec.prelude, PRELUDES),
                )
            )
    return found
