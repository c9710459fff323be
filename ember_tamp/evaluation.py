"""Success as the domain defines it: a skill succeeded when its action's effects hold.

The judge is the simulator's ground truth (a set of true atoms); the definition of success is
the PDDL action, so a new skill needs no success code of its own.
"""

from __future__ import annotations

from collections.abc import Iterable

from ember_tamp.planning.domain import ActionSchema, DomainSpec

ROBOT = "robot"


def effects_hold(schema: ActionSchema, binding: dict[str, str], atoms: frozenset[str]) -> bool:
    """Whether every effect of ``schema`` under ``binding`` holds in ``atoms`` (closed world)."""
    for effect in schema.effects:
        args = " ".join(binding.get(a, a) for a in effect.args)
        atom = f"({effect.predicate} {args})" if args else f"({effect.predicate})"
        if (atom in atoms) != effect.positive:
            return False
    return True


def skill_success(domain: DomainSpec, action: str, targets: Iterable[str], atoms: frozenset[str]) -> bool:
    """Whether ``action`` succeeded on the robot and any one of ``targets`` (its item argument)."""
    schema = domain.actions[action]
    robot_params = [v for v, t in schema.params if t == "robot"]
    others = [v for v, t in schema.params if t != "robot"]
    base = dict.fromkeys(robot_params, ROBOT)
    if not others:
        return effects_hold(schema, base, atoms)
    if len(others) != 1:
        raise ValueError(f"{action}: success is defined for at most one non-robot parameter")
    return any(effects_hold(schema, {**base, others[0]: t}, atoms) for t in targets)
