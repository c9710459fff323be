"""When the marker was let go in ``door_trace.py``'s insert-marker traces (the fifty-first session).

Per trace file: trials whose marker was let go before the hand first came over the holder (within
the ``over holder`` stage's 1.5 cm across), after it, with the hand never over it, or never.
Run from the repository root:
    python docs/results/fifty-first-session/trace_counts.py docs/results/fifty-first-session/trace-*.txt
"""

from __future__ import annotations

import re
import sys

LINE = re.compile(r"let go at step (\S+?)\), first within 1\.5 cm at (\S+?)\)")


def main(files: list[str]) -> None:
    for name in files:
        before: list[int] = []
        after = never_over = held = 0
        with open(name) as f:
            for line in f:
                m = LINE.search(line)
                if m is None:
                    continue
                let_go, over = m.groups()
                if let_go == "-":
                    held += 1
                elif over == "-":
                    never_over += 1
                elif int(let_go) < int(over):
                    before.append(int(let_go))
                else:
                    after += 1
        steps = f" (steps {min(before)}-{max(before)})" if before else ""
        print(
            f"{name}: let go before the hand first came over the holder {len(before)}{steps}, after {after}, "
            f"with the hand never over it {never_over}; never let go {held}"
        )


if __name__ == "__main__":
    main(sys.argv[1:])
