"""Every finished trial of an evaluation, one JSON line each, so that a stopped evaluation resumes.

``eval skills --log PATH`` and ``eval tasks --log PATH`` append each trial as it ends and, run
again with the same log, skip the trials it already holds for the same context: the table, the
method, the object split, the seed, the weights (their SHA-256) and, for ``eval skills``, the
MPC override (a goal's row names the SHA-256 of its file too). Each trial also records the
settings of the skills it ran (``skill_settings``: a row's skill, or for a goal all of them), so
a trial run before a change to a skill's YAML (its stages, its ``mpc:`` block) is run again. A
trial's start depends only on (seed, row, trial index), so a resumed evaluation meets exactly
the starts the stopped one would have. The log is opt-in: results measured before a change to
the code are not told apart from new ones, so after such a change use a new log.
"""

from __future__ import annotations

import hashlib
import json
import os
from collections.abc import Iterable
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ember_tamp.errors import Problem

if TYPE_CHECKING:
    from ember_tamp.skillspec import SkillSpec


def file_sha256(path: Path) -> str:
    """The SHA-256 of a file (the weights a trial ran on)."""
    digest = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def skill_settings(specs: Iterable[SkillSpec]) -> str:
    """A short SHA-256 of what these skills' YAML say (not where they lie, nor their comments)."""
    settings = {spec.name: spec.model_dump(mode="json") for spec in specs}
    return hashlib.sha256(json.dumps(settings, sort_keys=True).encode()).hexdigest()[:16]


class TrialLog:
    """The trials of one context recorded in a JSONL file; ``put`` appends, ``get`` reads back."""

    def __init__(self, path: Path, context: dict[str, Any]) -> None:
        self.path, self.context = path, json.loads(json.dumps(context))  # as it reads back
        self.problems: list[Problem] = []
        self._done: dict[tuple[str, int], tuple[str | None, dict[str, Any]]] = {}
        if not path.exists():
            return
        text = path.read_text()
        for n, line in enumerate(text.splitlines(), 1):
            try:
                record = json.loads(line)
                key = (str(record["row"]), int(record["trial"]))
                result = record["result"]
            except (json.JSONDecodeError, KeyError, TypeError, ValueError):
                self.problems.append(Problem("an unreadable trial record (cut off mid-write?), ignored", path, n))
                continue
            if record.get("context") == self.context:
                self._done[key] = (record.get("settings"), result)
        if text and not text.endswith("\n"):  # a torn last line stays one bad line, apart from the next
            with open(path, "a") as fh:
                fh.write("\n")

    def __len__(self) -> int:
        return len(self._done)

    def get(self, row: str, trial: int, settings: str | None = None) -> dict[str, Any] | None:
        """The recorded result of trial ``trial`` of ``row`` in this context, if it ran with these skill settings."""
        then, result = self._done.get((row, trial), (None, None))
        return result if result is not None and then == settings else None

    def put(self, row: str, trial: int, result: dict[str, Any], settings: str | None = None) -> None:
        """Append one finished trial (run with the skills ``settings`` names), flushed to disk before returning."""
        self.path.parent.mkdir(parents=True, exist_ok=True)
        record = {"context": self.context, "row": row, "trial": trial, "settings": settings, "result": result}
        with open(self.path, "a") as fh:
            fh.write(json.dumps(record) + "\n")
            fh.flush()
            os.fsync(fh.fileno())
        self._done[(row, trial)] = (settings, json.loads(json.dumps(result)))
