"""The grounding registry: atoms of the domain, at the level the classifiers see, and who grounds them.

A binding is a small frozen spec: an atom pattern such as ``(opened left-drawer)`` or
``(at ? desk)`` (``?``: some item), and either stage classifiers of the shared model or a lazy
``module:function`` entry point; ``head: true`` says the grounding heads (``heads.py``) read it
by default, the stages when the caller asks for the paper's binding. Reading and checking the
registry imports neither torch nor PyBullet. Bundled bindings come from
``domain/grounding.yaml``; third-party packages add theirs through the ``ember_tamp.grounding``
entry-point group, each entry a function returning a list of binding dictionaries in the same
form.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from importlib.metadata import entry_points
from pathlib import Path
from typing import TYPE_CHECKING, Any

import yaml

from ember_tamp import paths
from ember_tamp.errors import BadInput, Problem

if TYPE_CHECKING:
    from ember_tamp.planning.domain import ActionSchema

GROUNDING_YAML = paths.ROOT / "domain" / "grounding.yaml"
ENTRY_POINT_GROUP = "ember_tamp.grounding"
ANY = "?"


@dataclass(frozen=True)
class Binding:
    """One atom and what grounds it."""

    atom: str
    stages: tuple[str, ...] = ()
    entry_point: str | None = None
    source: str = "domain/grounding.yaml"
    head: bool = False  # read by the grounding heads (``heads.py``) unless the caller asks for the stages
    # Whether the cameras can read the atom with the arm at home. When not (an item in the cabinet
    # covers 0-5 pixels of one camera from there), a reading that it does not hold counts only on
    # the last frame of a skill that changed it (``ground_at`` end, both or split); elsewhere unknown.
    home: bool = True

    @property
    def predicate(self) -> str:
        return self.atom.strip("()").split()[0]

    @property
    def args(self) -> tuple[str, ...]:
        return tuple(self.atom.strip("()").split()[1:])

    def matches(self, atom: str) -> bool:
        """Whether a ground atom, e.g. ``(at object1 desk)``, is an instance of this pattern."""
        pattern = "^" + re.escape(self.atom).replace(re.escape(ANY), r"[^\s()]+") + "$"
        return re.match(pattern, atom) is not None


def _parse(raw: Any, source: str) -> list[Binding]:
    if not isinstance(raw, list):
        raise BadInput(Problem("expected a list of bindings under 'bindings:'", Path(source)))
    out = []
    for i, entry in enumerate(raw):
        if not isinstance(entry, dict) or "atom" not in entry or not ({"stages", "entry_point"} & set(entry)):
            raise BadInput(Problem(f"binding {i + 1}: expected 'atom' and 'stages' (or 'entry_point')", Path(source)))
        unknown = set(entry) - {"atom", "stages", "entry_point", "head", "home"}
        if unknown:
            raise BadInput(Problem(f"binding {i + 1}: unknown keys {sorted(unknown)}", Path(source)))
        atom = " ".join(str(entry["atom"]).split())
        if not re.fullmatch(r"\([a-z][a-z0-9-]*( [a-z0-9?-]+)*\)", atom):
            raise BadInput(Problem(f"binding {i + 1}: {atom!r} is not an atom like (opened left-drawer)", Path(source)))
        head, home = entry.get("head", False), entry.get("home", True)
        for key, value in (("head", head), ("home", home)):
            if not isinstance(value, bool):
                raise BadInput(Problem(f"binding {i + 1}: '{key}' must be true or false, not {value!r}", Path(source)))
        if "entry_point" in entry and not re.fullmatch(r"[A-Za-z_][\w.]*:[A-Za-z_]\w*", str(entry["entry_point"])):
            raise BadInput(
                Problem(f"binding {i + 1}: entry point {entry['entry_point']!r} is not 'module:function'", Path(source))
            )
        out.append(Binding(atom, tuple(entry.get("stages", ())), entry.get("entry_point"), source, head, home))
    return out


def load_registry(path: Path = GROUNDING_YAML, third_party: bool = True) -> list[Binding]:
    """The bundled bindings and, with ``third_party``, those of installed packages."""
    if not path.exists():
        raise BadInput(Problem("no grounding registry file", path))
    doc = yaml.safe_load(path.read_text()) or {}
    bindings = _parse(doc.get("bindings"), str(path))
    if third_party:
        for ep in entry_points(group=ENTRY_POINT_GROUP):
            bindings.extend(_parse(ep.load()(), f"entry point {ep.name} ({ep.value})"))
    return bindings


def stage_keys(bindings: list[Binding]) -> list[str]:
    """Every stage classifier the bindings use, once, in order."""
    seen: dict[str, None] = {}
    for b in bindings:
        for s in b.stages:
            seen.setdefault(s, None)
    return list(seen)


def literal_atom(literal: str) -> tuple[str, bool]:
    """A literal's atom and whether it is positive: ``(not (opened cabinet))`` is ``("(opened cabinet)", False)``."""
    if literal.startswith("(not "):
        return literal[5:-1].strip(), False
    return literal, True


def effect_literals(schema: ActionSchema, bindings: list[Binding], robot: str = "robot") -> list[str]:
    """The action's effects that a reading of ``bindings`` can tell, as literals of their atoms.

    The robot parameter is ``robot``; every other parameter is the bindings' wildcard ``?`` (the
    registry reads "some item in the gripper", not which). A positive effect is read by its
    pattern's binding; a negated one only where that binding names no wildcard, since ``(not (at ?
    desk))`` stays false while any other item is on the desk. E.g. a grasp: ``(in ? robot)`` and
    ``(grasped robot)``; a drawer's closing: ``(not (opened left-drawer))``.
    """
    robots = {v for v, t in schema.params if t == "robot"}
    atoms = {b.atom for b in bindings}
    out = []
    for lit in schema.effects:
        args = [robot if a in robots else ANY if a.startswith("?") else a for a in lit.args]
        atom = f"({' '.join((lit.predicate, *args))})"
        if atom in atoms and (lit.positive or ANY not in args):
            out.append(atom if lit.positive else f"(not {atom})")
    return out
