"""Both heads on the same validation chain frames: CE's run's own (chains with each skill's end).

python docs/results/forty-eighth-session/chain_frames.py RUN_FOLDER HEADS [HEADS ...]

Each atom's F1 (through each file's own calibration) where it is judged (`heads.targets`: an
item's place in a drawer or the cabinet only while it is open), on the three tasks' validation
chains of RUN_FOLDER (4 episodes each, the skills' last frames among them), validation objects.
"""

import sys
from pathlib import Path

import numpy as np

from ember_tamp.grounding import heads as hd
from ember_tamp.grounding.calibration import Platt
from ember_tamp.grounding.registry import load_registry

folder, files = Path(sys.argv[1]), [Path(p) for p in sys.argv[2:]]
obs, labels = [], []
for task in ("organize-desk", "organize-markers", "rearrange"):
    with np.load(folder / "frames" / "val" / f"chain-{task}-0.npz") as d:
        obs.append(d["obs"])
        labels += [frozenset(s.split("|")) - {""} for s in d["labels"]]
frames = np.concatenate(obs)
bindings = [b for b in load_registry() if b.head]
print(f"{len(frames)} frames of the validation chains")
rows = {}
for path in files:
    net, meta = hd.read(path)
    platt = {a: Platt(scale=s, bias=b) for a, (s, b) in meta["calibration"].items()}
    rows[path.name] = hd.scores(net, frames, labels, bindings, platt)
holds, judged = hd.targets(labels, bindings)
print("| atom | positives / judged | " + " | ".join(rows) + " |")
print("|---|---|" + "---|" * len(rows))
for j, b in enumerate(bindings):
    m = judged[:, j] > 0
    pos = int((holds[:, j][m] > 0).sum())
    print(f"| `{b.atom}` | {pos}/{int(m.sum())} | " + " | ".join(str(r[b.atom]) for r in rows.values()) + " |")
