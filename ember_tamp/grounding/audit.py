"""``ember-tamp eval grounding``: the classifiers against the simulator's ground truth.

Held-out states come from every skill row (the start, the middle and the end of an oracle run)
and every task start, with objects of the chosen split. Each registry atom is judged where the
cameras can see it: ``(at ? X)`` for a drawer or the cabinet only while it is open, and
``(inserted ?)`` only while the left drawer (the holder's) is open. Per atom: precision, recall
and F1 of "holds", and the frames where the classifiers err, saved for a person to look at.
The same states of the validation objects, with their truth, fit the atoms' calibration
(``calibrate``). ``from_run`` gives the audit a training run's own frames instead, the states the
robot's exploration made (``eval grounding --run``).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from ember_tamp.atomic import write_text
from ember_tamp.errors import BadInput, Problem, closest
from ember_tamp.grounding import calibration
from ember_tamp.grounding.belief import visible
from ember_tamp.grounding.calibration import Platt
from ember_tamp.grounding.grounder import Grounder
from ember_tamp.observation import tile, write_image


def collect(
    cameras: tuple[str, ...], split: str, seed: int, trials: int
) -> list[tuple[np.ndarray, frozenset[str], str]]:
    """(observation, true atoms, where it came from) for held-out states of every row and task."""
    from sim import oracle, samplers, truth
    from sim.scene import DeskScene

    states: list[tuple[np.ndarray, frozenset[str], str]] = []
    with DeskScene(cameras=cameras) as scene:
        for r, row in enumerate(samplers.SKILL_ROWS):
            for i in range(trials):
                start = samplers.sample_skill(scene, row, np.random.default_rng([seed, 1000 + r, i]), split)
                assert start.action is not None
                frames = [(scene.render(), truth.ground_truth(scene), f"{row} #{i} start")]
                log: list[tuple[np.ndarray, frozenset[str]]] = []

                def record(_: np.ndarray, log: list[tuple[np.ndarray, frozenset[str]]] = log) -> None:
                    log.append((scene.render(), truth.ground_truth(scene)))

                oracle.run(scene, oracle.ORACLES[start.action](scene, start.targets), 100, on_step=record)
                if log:
                    frames.append((*log[len(log) // 2], f"{row} #{i} middle"))
                    frames.append((*log[-1], f"{row} #{i} end"))
                states.extend(frames)
        for t, task in enumerate(samplers.TASKS):
            for i in range(trials):
                samplers.sample_task(scene, task, np.random.default_rng([seed, 2000 + t, i]), split)
                states.append((scene.render(), truth.ground_truth(scene), f"{task} #{i} start"))
    return states


def from_run(
    run: Path, cameras: tuple[str, ...], skill: str | None = None, every: int = 4
) -> list[tuple[np.ndarray, frozenset[str], str]]:
    """(observation, true atoms, where) for every ``every``-th frame of a training run's own trajectories.

    The frames the robot's own exploration made (``skill``'s only, if named), with D's record of
    the true atoms (the simulator's, which the learner never reads): the audit of the states the
    scripted runs of ``collect`` never reach. BadInput (exit 2) for a folder with no dataset, a
    skill it holds no trajectory of (the closest named) or frames of other cameras.
    """
    from ember_tamp.learning.dataset import EpisodeStore

    if not (run / "data" / "manifest.jsonl").exists():
        raise BadInput(Problem("no dataset here: a training run's folder holds data/manifest.jsonl", run))
    D = EpisodeStore(run / "data", readonly=True)
    held = sorted({e.skill for e in D.entries if e.length > 0})
    if skill is not None and skill not in held:
        seen = f"no trajectory of {skill!r} in this run; it holds {', '.join(held) or 'none'}"
        raise BadInput(Problem(seen, run, hint=closest(skill, held)))
    states: list[tuple[np.ndarray, frozenset[str], str]] = []
    for e in D.entries:
        if e.length == 0 or skill not in (None, e.skill):
            continue
        obs, truth = D.obs(e.index), D.record(e.index)["truth"]
        if obs.shape[1] != len(cameras):
            seen = f"the run's frames hold {obs.shape[1]} cameras; the grounding reads {len(cameras)}"
            raise BadInput(Problem(seen, run))
        where = f"{run.name}/{e.skill}#{e.index}"  # the frames stay views of D's memory maps, paged in as read
        states += [(obs[t], frozenset(truth[t]), f"{where}:{t}") for t in range(0, len(truth), every)]
    return states


def f1(fires: np.ndarray, truth: np.ndarray) -> float | None:
    """F1 of boolean readings against the truth; None when nothing holds and nothing fires."""
    tp, fp, fn = int((fires & truth).sum()), int((fires & ~truth).sum()), int((~fires & truth).sum())
    return 2 * tp / (2 * tp + fp + fn) if tp + fp + fn else None


#: The list an audit keeps in its ``errors_dir`` of the frames it wrote there, one name a line.
FRAMES_LIST = "audit-frames.txt"


def earlier_frames(errors_dir: Path) -> list[Path]:
    """The numbered frames an earlier audit wrote in ``errors_dir``, which the next audit replaces.

    Raises BadInput if the folder holds numbered PNGs that no audit listed (a person's own, or an
    audit's from before the list was kept): the audit would write over them, so it refuses.
    """
    if not errors_dir.is_dir():
        return []
    listed = errors_dir / FRAMES_LIST
    ours = set(listed.read_text().split()) if listed.is_file() else set()
    numbered = sorted(p for p in errors_dir.glob("*.png") if p.stem.isdigit())
    foreign = [p.name for p in numbered if p.name not in ours]
    if foreign:
        shown = ", ".join(foreign[:3]) + (f" and {len(foreign) - 3} more" if len(foreign) > 3 else "")
        raise BadInput(
            Problem(
                f"holds numbered frames that no audit wrote ({shown}; an audit lists its own in {FRAMES_LIST}); "
                "an audit numbers its misread frames 0000.png, 0001.png, ... there: give --errors another "
                "folder, or empty this one",
                errors_dir,
            )
        )
    return numbered


def audit(
    grounder: Grounder,
    states: list[tuple[np.ndarray, frozenset[str], str]],
    errors_dir: Path | None = None,
    batch: int = 64,
) -> dict[str, Any]:
    """Per-atom precision, recall, F1 over the states; the misread frames written to ``errors_dir``.

    The folder's frames are this audit's alone: the frames an earlier audit numbered there (those
    its ``audit-frames.txt`` lists) are removed first, so a folder never mixes two audits'
    misreadings under one numbering; numbered PNGs no audit listed stop it (``earlier_frames``).
    """
    if errors_dir is not None:
        for old in earlier_frames(errors_dir):
            old.unlink()
        if (errors_dir / FRAMES_LIST).is_file():  # the removed frames' names give no leave to remove a later file
            write_text(errors_dir / FRAMES_LIST, "")
    counts = {b.atom: {"tp": 0, "fp": 0, "fn": 0, "tn": 0} for b in grounder.bindings}
    errors: list[dict[str, Any]] = []
    written: list[str] = []
    for start in range(0, len(states), batch):
        chunk = states[start : start + batch]
        readings = grounder.read(np.stack([s[0] for s in chunk]))
        for (obs, true_atoms, where), row in zip(chunk, readings, strict=True):
            for b, r in zip(grounder.bindings, row, strict=True):
                if not visible(b.atom, true_atoms):
                    continue
                truth_holds = any(b.matches(a) for a in true_atoms)
                said = bool(r.holds)
                key = ("t" if said == truth_holds else "f") + ("p" if said else "n")
                counts[b.atom][key] += 1
                if said != truth_holds:
                    entry = {"state": where, "atom": b.atom, "p": round(r.p, 3), "truth": truth_holds}
                    if errors_dir is not None:
                        name = f"{len(errors):04d}.png"
                        written.append(name)  # listed before it is written: a crash leaves no unlisted frame
                        write_text(errors_dir / FRAMES_LIST, "\n".join(written) + "\n")
                        write_image(errors_dir / name, tile(obs))
                        entry["frame"] = str(errors_dir / name)
                    errors.append(entry)
    atoms = {}
    for atom, c in counts.items():
        precision = c["tp"] / (c["tp"] + c["fp"]) if c["tp"] + c["fp"] else 1.0
        recall = c["tp"] / (c["tp"] + c["fn"]) if c["tp"] + c["fn"] else 1.0
        f1 = 2 * precision * recall / (precision + recall) if precision + recall else 0.0
        atoms[atom] = {
            "precision": round(precision, 4),
            "recall": round(recall, 4),
            "f1": round(f1, 4),
            "positives": c["tp"] + c["fn"],
            "judged": sum(c.values()),
        }
    return {"states": len(states), "atoms": atoms, "errors": errors}


def calibrate(
    grounder: Grounder, states: list[tuple[np.ndarray, frozenset[str], str]], batch: int = 64
) -> dict[str, Platt]:
    """Fit each atom's Platt map on the states where the cameras can see it (their truth known)."""
    logits: dict[str, list[float]] = {b.atom: [] for b in grounder.bindings}
    labels: dict[str, list[bool]] = {b.atom: [] for b in grounder.bindings}
    for start in range(0, len(states), batch):
        chunk = states[start : start + batch]
        values = grounder.atom_logits(np.stack([s[0] for s in chunk]))
        for (_, true_atoms, _), row in zip(chunk, values, strict=True):
            for b, logit in zip(grounder.bindings, row, strict=True):
                if visible(b.atom, true_atoms):
                    logits[b.atom].append(float(logit))
                    labels[b.atom].append(any(b.matches(a) for a in true_atoms))
    return calibration.fit(logits, labels)
