"""The thirty-sixth session's figures, read from its records by the thirty-fourth session's tally.

Run from the repository root::

    python docs/results/thirty-sixth-session/tally.py training ARM...   # true / believed successes per 60 trajectories
    python docs/results/thirty-sixth-session/tally.py val ROW ARM...     # successes per validation seed
    python docs/results/thirty-sixth-session/tally.py record ARM...      # per trajectory, as JSON (training.json)

The same commands as ../thirty-fourth-session/tally.py, on this session's runs (runs/s38/ARM) and
its committed trial logs (val/, written by val.sh).
"""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

HERE = Path(__file__).parent
_spec = importlib.util.spec_from_file_location("tally34", HERE.parent / "thirty-fourth-session" / "tally.py")
assert _spec is not None and _spec.loader is not None
tally = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(tally)
tally.RUNS, tally.LOGS = Path("runs/s38"), HERE / "val"

if __name__ == "__main__":
    what, *rest = sys.argv[1:]
    if what == "training":
        tally.training(rest)
    elif what == "record":
        tally.record(rest)
    else:
        tally.val(rest[0], rest[1:])
