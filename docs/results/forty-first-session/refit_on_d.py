"""The shipped grounding heads fine-tuned on robot frames: do they read the robot's own frames once shown them.

Run from the repository root::

    python docs/results/forty-first-session/refit_on_d.py OUT.safetensors STEPS RUN:SKILL [RUN:SKILL ...]

A diagnostic (addendum 5 of this session's protocol), never shipped. Every second frame of each
SKILL's own trajectories in RUN's D (random-action and MPC ones), labelled with D's record of the
true atoms (the simulator's labels standing for a person's, as for the heads' own frames), each
atom judged where the cameras see what decides it (`heads.targets`). The shipped heads' network
is fitted on them for STEPS steps of 64 frames (Adam, lr 3e-4, the heads' augmentation) and
written as heads (fp16) with an identity calibration, so that `eval grounding --heads OUT` and
`audit_on_d.py --heads OUT` read it as they read the shipped file.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import torch
from torch import nn

from ember_tamp.grounding import audit
from ember_tamp.grounding import heads as heads_module
from ember_tamp.grounding.calibration import Platt
from ember_tamp.grounding.registry import load_registry

SHIPPED = Path("weights/grounding.safetensors")


def frames(specs: list[str], cameras: tuple[str, ...], every: int = 2) -> tuple[np.ndarray, list[frozenset[str]]]:
    """Every ``every``-th frame of each RUN:SKILL's own trajectories, with its true atoms (``audit.from_run``)."""
    states = [s for spec in specs for s in audit.from_run(Path(spec.split(":")[0]), cameras, spec.split(":")[1], every)]
    return np.stack([obs for obs, _, _ in states]), [truth for _, truth, _ in states]


def main(out: Path, steps: int, specs: list[str]) -> None:
    torch.set_num_threads(2)
    net, meta = heads_module.read(SHIPPED)
    atoms = list(meta["atoms"])
    by_atom = {b.atom: b for b in load_registry()}
    obs, labels = frames(specs, tuple(meta["cameras"]))
    y, m = heads_module.targets(labels, [by_atom[a] for a in atoms])
    print(f"{len(obs)} frames; positives per atom: {dict(zip(atoms, y.mul(m).sum(0).int().tolist(), strict=True))}")
    net.train()
    opt = torch.optim.Adam(net.parameters(), 3e-4)
    g = torch.Generator().manual_seed(41)
    for step in range(1, steps + 1):
        i = torch.randint(len(obs), (64,), generator=g)
        x = heads_module.augment(heads_module.to_float(obs[i.numpy()]), 3, g)
        loss = nn.functional.binary_cross_entropy_with_logits(net(x), y[i], reduction="none")
        loss = (loss * m[i]).sum() / m[i].sum().clamp(min=1.0)
        opt.zero_grad()
        loss.backward()  # type: ignore[no-untyped-call]
        opt.step()
        if step % 250 == 0:
            print(f"step {step}: loss {loss.item():.4f}", flush=True)
    cfg = heads_module.HeadsConfig(**meta["config"])
    provenance = {"refit_on": specs, "refit_steps": steps, "refit_from": str(SHIPPED)}
    identity = {a: Platt() for a in atoms}
    heads_module.save(
        net.eval(), out, atoms, tuple(meta["cameras"]), meta["domain_sha256"], cfg, identity, **provenance
    )
    print(f"wrote {out}")


if __name__ == "__main__":
    main(Path(sys.argv[1]), int(sys.argv[2]), sys.argv[3:])
