"""The skill registry: which executor runs each PDDL action.

Executors are found by name through a table of lazy ``module:Class`` entries; third-party
packages add theirs through the ``ember_tamp.executors`` entry-point group (name → class).
A skill's YAML may name its own ``executor`` and a scripted ``prelude``; otherwise the run's
``--executor`` runs it. Listing the table imports nothing.
"""

from __future__ import annotations

import importlib
from importlib.metadata import entry_points

from ember_tamp.errors import BadInput, Problem, closest

ENTRY_POINT_GROUP = "ember_tamp.executors"
LEARNED_METHODS = ("ember", "ember-no-dynamics", "ember-no-vae", "bee", "ember-skill-reward")
PRELUDES = ("reorient-marker",)  # the scripted controllers a skill's YAML may run first (`prelude:`)

EXECUTORS: dict[str, str] = {
    "oracle": "ember_tamp.execution.executors:OracleExecutor",
    **dict.fromkeys(LEARNED_METHODS, "ember_tamp.execution.executors:LearnedExecutor"),
}


def executor_names() -> list[str]:
    """Every executor name: the bundled ones and installed packages' (not imported)."""
    return [*EXECUTORS, *(ep.name for ep in entry_points(group=ENTRY_POINT_GROUP))]


def executor_class(name: str) -> type:
    """The executor class for ``name``; BadInput naming the closest known one."""
    if name in EXECUTORS:
        module, _, attr = EXECUTORS[name].partition(":")
        cls: type = getattr(importlib.import_module(module), attr)
        return cls
    for ep in entry_points(group=ENTRY_POINT_GROUP):
        if ep.name == name:
            loaded: type = ep.load()
            return loaded
    names = executor_names()
    raise BadInput(Problem(f"unknown executor {name!r}; executors are {', '.join(names)}", hint=closest(name, names)))
