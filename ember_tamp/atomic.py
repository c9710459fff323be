"""Atomic writes: a crash never leaves a half-written file under the final name."""

from __future__ import annotations

import os
import tempfile
from collections.abc import Callable
from pathlib import Path


def publish(tmp: str | Path, path: Path) -> None:
    """Give a finished temporary file the usual permissions and rename it into place.

    ``tempfile.mkstemp`` creates files readable by their owner only; a published file gets what
    ``open`` would have given it (0666 less the umask).
    """
    mask = os.umask(0)
    os.umask(mask)
    os.chmod(tmp, 0o666 & ~mask)
    os.replace(tmp, path)


def write_via(path: Path, write: Callable[[str], object], suffix: str = ".tmp") -> None:
    """``write(tmp)`` writes a temporary file in ``path``'s folder, then it is renamed to ``path``.

    ``suffix`` is the temporary file's, for writers that choose a format by it (".png").
    """
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=suffix)
    os.close(fd)
    try:
        write(tmp)
        publish(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)


def write_text(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` through a temporary file in the same folder and a rename."""
    write_via(path, lambda tmp: Path(tmp).write_text(text))
