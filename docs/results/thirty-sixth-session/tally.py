"""The thirty-sixth session's figures: the thirty-fifth session's tally on this session's records.

Run from the repository root::

    python docs/results/thirty-sixth-session/tally.py training ARM...   # true / believed successes per 60 trajectories
    python docs/results/thirty-sixth-session/tally.py val ROW ARM...     # successes per validation seed
    python docs/results/thirty-sixth-session/tally.py record ARM...      # per trajectory, as JSON

on this session's runs (runs/s38/ARM) and its committed trial logs (val/, written by val.sh).
"""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

HERE = Path(__file__).parent
_spec = importlib.util.spec_from_file_location("tally35", HERE.parent / "thirty-fifth-session" / "tally.py")
assert _spec is not None and _spec.loader is not None
tally35 = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(tally35)

if __name__ == "__main__":
    tally35.main(sys.argv[1:], Path("runs/s38"), HERE / "val")
