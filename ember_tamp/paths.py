"""Where the project's data lives: the domain, the goals, the skill configurations."""

from __future__ import annotations

from pathlib import Path

#: The repository root (the package is installed editable; see README).
ROOT = Path(__file__).resolve().parent.parent
DOMAIN = ROOT / "domain" / "ember.pddl"
GOALS = ROOT / "goals"
SKILLS = ROOT / "skills"


def resolve(path: Path) -> Path:
    """``path`` as given if it exists from the working directory, else from the repository root.

    This lets ``ember-tamp plan --goal goals/rearrange.pddl`` work from any directory.
    """
    if path.exists() or path.is_absolute():
        return path
    rooted = ROOT / path
    return rooted if rooted.exists() else path
