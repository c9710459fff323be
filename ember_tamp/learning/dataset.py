"""The dataset D: episodes the robot collected, on disk, one directory per episode.

Layout of ``<run>/data``::

    manifest.jsonl            one line per complete episode, appended after it is in place
    000017/obs.npy            uint8 (T + 1, n_cameras, 64, 64, 3): the pixels, memory-mapped
    000017/steps.npz          actions (T, 5) float32, stage (T + 1,) int16: the stage index
                              the executor was in at each frame; and, where a person was asked
                              about some frames (``label_queries``), labels (T + 1, n_stages)
                              int8: 1 where they said the skill's stage holds, 0 where not,
                              -1 where they were not asked; and terminal, a 0-d bool, in an
                              episode that ended for good (``mpc.release_steps``). The
                              learner may read these.
    000017/truth.json         the simulator's true atoms per frame, and in ``info`` the row,
                              the judged outcome and (``stages``) which of the skill's stages
                              truly held at each frame: for evaluation only; the learner never
                              opens it

An episode is written into ``.000017.tmp/`` and renamed into place (atomic on POSIX), then its
manifest line is appended with the sizes of its files. A crash loses at most the episode in
flight; a leftover ``.tmp`` directory, or an episode whose files do not match its manifest
line, is detected, reported and skipped, never loaded.
"""

from __future__ import annotations

import json
import os
import shutil
from collections import OrderedDict
from collections.abc import Collection
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np


@dataclass
class Episode:
    """One trajectory: what the robot saw and did while running one skill."""

    skill: str
    obs: np.ndarray  # uint8 (T + 1, n_cameras, H, W, 3)
    actions: np.ndarray  # float32 (T, 5)
    stages: np.ndarray  # int16 (T + 1,)
    truth: list[list[str]] = field(default_factory=list)  # privileged, evaluation only
    info: dict[str, Any] = field(default_factory=dict)
    labels: np.ndarray | None = None  # int8 (T + 1, n_stages): a person's answers, -1 unasked
    terminal: bool = False  # it ended for good (mpc.release_steps): Eq. 4 stops at its last frame


@dataclass(frozen=True)
class Entry:
    index: int
    skill: str
    length: int
    obs_bytes: int


class EpisodeStore:
    """D, streamed from disk: appending is atomic, sampling reads memory-mapped pixels."""

    def __init__(self, root: Path, cache: int = 64, readonly: bool = False) -> None:
        """Open (or, unless ``readonly``, create) D at ``root``.

        A read-only store (another run's D, read by ``train --dataset``) never writes: it
        leaves a half-written episode of a run still collecting where it is, and refuses ``append``.
        """
        self.root, self.readonly = root, readonly
        if not readonly:
            root.mkdir(parents=True, exist_ok=True)
        self.problems: list[str] = []
        for tmp in root.glob(".*.tmp"):
            if readonly:
                self.problems.append(f"ignored an episode being written (or left half-written): {tmp.name}")
                continue
            self.problems.append(f"removed an episode left half-written by an interrupted run: {tmp.name}")
            shutil.rmtree(tmp)
        self.entries: list[Entry] = []
        manifest = root / "manifest.jsonl"
        if manifest.exists():
            for line in manifest.read_text().splitlines():
                if not line.strip():
                    continue
                try:
                    e = Entry(**json.loads(line))
                except (json.JSONDecodeError, TypeError):
                    self.problems.append(f"skipped a malformed manifest line: {line[:60]!r}")
                    continue
                obs = self._dir(e.index) / "obs.npy"
                if not obs.exists() or obs.stat().st_size != e.obs_bytes:
                    self.problems.append(f"skipped episode {e.index:06d}: its files do not match the manifest")
                    continue
                self.entries.append(e)
        self._cache: OrderedDict[int, np.ndarray] = OrderedDict()
        self._steps: dict[int, dict[str, np.ndarray]] = {}
        self._cache_size = cache

    def _dir(self, index: int) -> Path:
        return self.root / f"{index:06d}"

    def __len__(self) -> int:
        return len(self.entries)

    @property
    def frames(self) -> int:
        return sum(e.length + 1 for e in self.entries)

    def append(self, ep: Episode) -> Entry:
        """Write one episode atomically and record it in the manifest."""
        if self.readonly:
            raise PermissionError(f"{self.root} was opened read-only")
        index = (self.entries[-1].index + 1) if self.entries else 0
        tmp = self.root / f".{index:06d}.tmp"
        tmp.mkdir()
        np.save(tmp / "obs.npy", np.ascontiguousarray(ep.obs, dtype=np.uint8))
        actions, stages = ep.actions.astype(np.float32), ep.stages.astype(np.int16)
        arrays: dict[str, np.ndarray] = {"actions": actions, "stages": stages}
        if ep.labels is not None:
            arrays["labels"] = ep.labels.astype(np.int8)
        if ep.terminal:
            arrays["terminal"] = np.array(True)
        np.savez(tmp / "steps.npz", **arrays)  # type: ignore[arg-type]  # (the stub types allow_pickle as a kwarg)
        (tmp / "truth.json").write_text(json.dumps({"truth": ep.truth, "info": ep.info}))
        for f in tmp.iterdir():
            with open(f, "rb") as fh:
                os.fsync(fh.fileno())
        os.replace(tmp, self._dir(index))
        entry = Entry(index, ep.skill, len(ep.actions), (self._dir(index) / "obs.npy").stat().st_size)
        with open(self.root / "manifest.jsonl", "a") as fh:
            fh.write(json.dumps(entry.__dict__) + "\n")
            fh.flush()
            os.fsync(fh.fileno())
        self.entries.append(entry)
        return entry

    def obs(self, index: int) -> np.ndarray:
        """The pixels of an episode, memory-mapped (a few are kept open)."""
        if index in self._cache:
            self._cache.move_to_end(index)
            return self._cache[index]
        arr = np.load(self._dir(index) / "obs.npy", mmap_mode="r")
        self._cache[index] = arr
        if len(self._cache) > self._cache_size:
            self._cache.popitem(last=False)
        return arr

    def steps(self, index: int) -> dict[str, np.ndarray]:
        """An episode's ``actions`` and ``stages``, and its ``labels`` where it has any."""
        if index not in self._steps:
            with np.load(self._dir(index) / "steps.npz") as z:
                self._steps[index] = {k: z[k] for k in z.files}
        return self._steps[index]

    def record(self, index: int) -> dict[str, Any]:
        """An episode's privileged record: ``truth`` (the true atoms per frame) and ``info``.

        For evaluation and diagnosis only; the learner never reads it.
        """
        record: dict[str, Any] = json.loads((self._dir(index) / "truth.json").read_text())
        return record

    def sample_windows(
        self, batch: int, L: int, rng: np.random.Generator, among: Collection[int] | None = None
    ) -> tuple[np.ndarray, np.ndarray]:
        """B windows of L steps: obs (B, L + 1, ...) uint8 and actions (B, L, 5), of the episodes ``among`` or all."""
        usable = [e for e in self.entries if e.length >= L and (among is None or e.index in among)]
        picks = rng.integers(len(usable), size=batch)
        obs, acts = [], []
        for i in picks:
            e = usable[int(i)]
            t = int(rng.integers(e.length - L + 1))
            obs.append(self.obs(e.index)[t : t + L + 1])
            acts.append(self.steps(e.index)["actions"][t : t + L])
        return np.stack(obs), np.stack(acts)

    def sample_frames(self, batch: int, rng: np.random.Generator) -> np.ndarray:
        """B frames from anywhere in D (the negatives of Eq. 3)."""
        picks = rng.integers(len(self.entries), size=batch)
        out = []
        for i in picks:
            e = self.entries[int(i)]
            out.append(self.obs(e.index)[int(rng.integers(e.length + 1))])
        return np.stack(out)
