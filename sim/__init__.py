"""The PyBullet desk scene that stands in for the paper's robot: Panda, drawers, cabinet, cameras."""

from __future__ import annotations

import ctypes
import os
import sys


def _import_pybullet_quietly() -> None:
    """Import pybullet with its C-level banner ("pybullet build time ...") kept off stdout.

    The banner would otherwise corrupt the JSON that ``ember-tamp ... --json`` prints.
    """
    if "pybullet" in sys.modules:
        return
    sys.stdout.flush()
    saved, devnull = os.dup(1), os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, 1)
    try:
        import pybullet  # noqa: F401

        ctypes.CDLL(None).fflush(None)
    finally:
        os.dup2(saved, 1)
        os.close(saved)
        os.close(devnull)


_import_pybullet_quietly()
