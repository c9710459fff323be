"""Every finished trial of an evaluation, one JSON line each, so that a stopped evaluation resumes.

``eval skills --log PATH`` and ``eval tasks --log PATH`` append each trial as it ends and, run
again with the same log, skip the trials it already holds for the same context: the table, the
method, the object split, the seed, the weights (their SHA-256) and, for ``eval skills``, the
MPC override (a goal's row names the SHA-256 of its file too). A trial's start depends only on
(seed, row, trial index), so a resumed evaluation meets exactly the starts the stopped one
would have. The log is opt-in: results measured before a change to the code are not told apart
from new ones, so after such a change use a new log.
"""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path
from typing import Any

from ember_tamp.errors import Problem


def file_sha256(path: Path) -> str:
    """The SHA-256 of a file (the weights a trial ran on)."""
    digest = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


class TrialLog:
    """The trials of one context recorded in a JSONL file; ``put`` appends, ``get`` reads back."""

    def __init__(self, path: Path, context: dict[str, Any]) -> None:
        self.path, self.context = path, json.loads(json.dumps(context))  # as it reads back
        self.problems: list[Problem] = []
        self._done: dict[tuple[str, int], dict[str, Any]] = {}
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
                self._done[key] = result
        if text and not text.endswith("\n"):  # a torn last line stays one bad line, apart from the next
            with open(path, "a") as fh:
                fh.write("\n")

    def __len__(self) -> int:
        return len(self._done)

    def get(self, row: str, trial: int) -> dict[str, Any] | None:
        """The recorded result of trial ``trial`` of ``row`` in this context, if any."""
        return self._done.get((row, trial))

    def put(self, row: str, trial: int, result: dict[str, Any]) -> None:
        """Append one finished trial, flushed to disk before returning."""
        self.path.parent.mkdir(parents=True, exist_ok=True)
        line = json.dumps({"context": self.context, "row": row, "trial": trial, "result": result})
        with open(self.path, "a") as fh:
            fh.write(line + "\n")
            fh.flush()
            os.fsync(fh.fileno())
        self._done[(row, trial)] = json.loads(json.dumps(result))
