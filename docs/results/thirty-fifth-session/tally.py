"""The thirty-fifth session's figures, read from its records by the thirty-fourth session's tally.

Run from the repository root::

    python docs/results/thirty-fifth-session/tally.py training ARM...   # true / believed successes per 60 trajectories
    python docs/results/thirty-fifth-session/tally.py val ROW ARM...     # successes per validation seed
    python docs/results/thirty-fifth-session/tally.py record ARM...      # per trajectory, as JSON (training.json)

The same commands as ../thirty-fourth-session/tally.py, on this session's runs (runs/s37/ARM) and
its committed trial logs (val/, written by val.sh); ``main`` serves a later session's runs too,
as do the environment's TALLY_RUNS and TALLY_LOGS (the thirty-seventh session's runs/s39 and
docs/results/thirty-seventh-session/val).
"""

from __future__ import annotations

import importlib.util
import os
import sys
from pathlib import Path

HERE = Path(__file__).parent
_spec = importlib.util.spec_from_file_location("tally34", HERE.parent / "thirty-fourth-session" / "tally.py")
assert _spec is not None and _spec.loader is not None
tally = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(tally)


def main(argv: list[str], runs: Path = Path("runs/s37"), logs: Path = HERE / "val") -> None:
    """One of the three commands above, on ``runs`` and the trial logs in ``logs``."""
    tally.RUNS, tally.LOGS = runs, logs
    what, *rest = argv
    if what == "training":
        tally.training(rest)
    elif what == "record":
        tally.record(rest)
    else:
        tally.val(rest[0], rest[1:])


if __name__ == "__main__":
    main(sys.argv[1:], Path(os.environ.get("TALLY_RUNS", "runs/s37")), Path(os.environ.get("TALLY_LOGS", HERE / "val")))
