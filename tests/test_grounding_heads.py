"""Grounding heads and entry-point bindings: who reads an atom, the heads file, fitting that resumes."""

from __future__ import annotations

import json
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest
import torch
from catalog import DOMAIN
from typer.testing import CliRunner

from ember_tamp.cli import app
from ember_tamp.errors import BadInput
from ember_tamp.grounding import heads as hd
from ember_tamp.grounding.calibration import Platt
from ember_tamp.grounding.grounder import Grounder
from ember_tamp.grounding.registry import _parse, load_registry, stage_keys
from ember_tamp.learning import checkpoint
from ember_tamp.learning.config import LearnerConfig
from ember_tamp.learning.models import EmberModel
from ember_tamp.planning.domain import load_domain

runner = CliRunner()
SPEC = load_domain(DOMAIN)
CAMERAS = LearnerConfig().cameras
TINY = hd.HeadsConfig(channels=(4, 4, 4, 4), hidden=8, steps=4, checkpoint_every=2, batch=8, shift=2)
OBS = np.random.default_rng(0).integers(0, 255, (3, len(CAMERAS), 64, 64, 3), dtype=np.uint8)


def _model() -> EmberModel:
    model = EmberModel(LearnerConfig(z_dim=8, channels=(8, 16, 16, 16), hidden=32, head_layers=3))
    for s in stage_keys(load_registry()):
        model.add_stage(s)
    return model


def _heads(bias: dict[str, float] | None = None) -> hd.Heads:
    torch.manual_seed(0)
    atoms = [b.atom for b in load_registry()]
    net = hd.GroundingNet(len(CAMERAS), len(atoms), TINY.channels, TINY.hidden)
    return hd.Heads(net, atoms, CAMERAS, {a: Platt(bias=v) for a, v in (bias or {}).items()})


def test_head_atoms_are_read_by_the_heads_and_only_stage_atoms_take_the_weights_calibration() -> None:
    bindings = load_registry()
    assert all(b.head for b in bindings)  # the bundled registry: every atom, its stages kept for --stages
    weights_calibration = {b.atom: Platt(bias=-80.0) for b in bindings}  # would make every atom false
    by_heads = Grounder(_model(), bindings, calibration=weights_calibration, heads=_heads({"(opened cabinet)": 80.0}))
    assert by_heads.sources == ["heads"] * len(bindings) and by_heads.stages == []
    readings = {r.atom: r for r in by_heads.ground(OBS[0])}
    assert readings["(opened cabinet)"].p > 0.999  # the heads' own calibration, not the weights'
    with pytest.raises(BadInput, match="no output for"):
        Grounder(_model(), bindings, heads=hd.Heads(_heads().net, _heads().atoms[:-1], CAMERAS, {}))
    with pytest.raises(BadInput, match="the heads see cameras"):
        Grounder(_model(), bindings, heads=hd.Heads(_heads().net, _heads().atoms, CAMERAS[::-1], {}))
    by_stages = Grounder(_model(), bindings, calibration=weights_calibration)  # --stages: the paper's binding
    assert by_stages.sources == ["stages"] * len(bindings)
    assert all(r.p < 1e-6 for r in by_stages.ground(OBS[0]))
    batch = by_heads.read(OBS)
    for i in range(len(OBS)):
        assert [r.p for r in batch[i]] == pytest.approx([r.p for r in by_heads.ground(OBS[i])], abs=1e-5)


def test_heads_file_round_trip_and_refusals(tmp_path: Path) -> None:
    heads = _heads()
    atoms = heads.atoms
    path = tmp_path / "g.safetensors"
    hd.save(heads.net, path, atoms, CAMERAS, SPEC.sha256, TINY, {atoms[0]: Platt(scale=0.5, bias=1.0)})
    loaded = hd.load(path, CAMERAS, atoms)
    got, want = loaded.logits(OBS), heads.logits(OBS)
    assert got[atoms[0]] == pytest.approx(0.5 * want[atoms[0]] + 1.0, abs=0.02)  # fp16 weights
    assert got[atoms[1]] == pytest.approx(want[atoms[1]], abs=0.02)

    def refused(message: str, *args: object) -> None:
        with pytest.raises(BadInput) as e:
            hd.load(*args)  # type: ignore[arg-type]
        assert message in str(e.value), str(e.value)

    # Heads fitted for another version of the domain serve the atoms they have outputs for.
    hd.save(heads.net, tmp_path / "old.safetensors", atoms, CAMERAS, "0" * 64, TINY, {})
    assert hd.load(tmp_path / "old.safetensors", CAMERAS, atoms).atoms == atoms
    refused("the heads see cameras", path, CAMERAS[:3], atoms)
    refused("no output for (charged robot)", path, CAMERAS, [*atoms, "(charged robot)"])
    refused("no grounding heads here", tmp_path / "none.safetensors", CAMERAS, atoms)
    (tmp_path / "junk.safetensors").write_text("not a tensor file")
    refused("not a safetensors file", tmp_path / "junk.safetensors", CAMERAS, atoms)
    learner = tmp_path / "learner.safetensors"
    checkpoint.save(_model(), learner, SPEC.sha256)
    refused("not grounding heads", learner, CAMERAS, atoms)
    # Heads that see other cameras than the weights are refused when the grounder is built.
    other = tmp_path / "other-cameras.safetensors"
    hd.save(heads.net, other, atoms, (*CAMERAS[:3], "right-waist"), SPEC.sha256, TINY, {})
    with pytest.raises(BadInput, match="the heads see cameras"):
        Grounder.from_checkpoint(learner, SPEC.sha256, load_registry(), heads=other)
    assert Grounder.from_checkpoint(learner, SPEC.sha256, load_registry(), heads=path).sources[0] == "heads"


def _synthetic_frames(folder: Path, n: int = 3) -> None:
    rng = np.random.default_rng(1)
    labels = ["(opened left-drawer)", "(at object1 desk)|(opened cabinet)", ""]
    for name in (job.name for job in hd.jobs("train", TINY)):
        obs = rng.integers(0, 255, (n, len(CAMERAS), 64, 64, 3), dtype=np.uint8)
        hd._save_npz(hd.chunk_path(folder, "train", name), obs, np.array(labels[:n]))


def test_fitting_resumes_where_it_stopped(tmp_path: Path) -> None:
    bindings = load_registry()
    straight, stopped = tmp_path / "straight", tmp_path / "stopped"
    for folder in (straight, stopped):
        _synthetic_frames(folder)
    six = TINY.model_copy(update={"steps": 6})
    whole = hd.fit(straight, bindings, CAMERAS, six)
    hd.fit(stopped, bindings, CAMERAS, TINY)  # stops at step 4, its checkpoint written
    assert torch.load(stopped / "heads.ckpt.pt", weights_only=False)["step"] == 4
    resumed = hd.fit(stopped, bindings, CAMERAS, six)
    for (k, a), b in zip(whole.state_dict().items(), resumed.state_dict().values(), strict=True):
        assert torch.equal(a, b), k
    # Fitted another way (here wider), the checkpoint is not resumed: the fit starts over.
    wider = hd.fit(stopped, bindings, CAMERAS, six.model_copy(update={"hidden": 12}))
    assert wider.head[0].out_features == 12
    assert torch.load(stopped / "heads.ckpt.pt", weights_only=False)["step"] == 6


def test_augment_shifts_each_image_within_its_border() -> None:
    x = torch.zeros(2, 4, 3, 64, 64)
    x[..., 30:34, 30:34] = 1.0
    out = hd.augment(x, 3, torch.Generator().manual_seed(0))
    assert out.shape == x.shape and out.max() <= 1.0
    centres = [(img[0] > 0.5).nonzero().float().mean(0) for img in out.reshape(8, 3, 64, 64)]
    assert all((c - 31.5).abs().max() <= 3.0 for c in centres)
    assert len({tuple(c.tolist()) for c in centres}) > 1  # not one shift for the whole batch


def test_entry_point_bindings_are_read_through_their_factory(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    (tmp_path / "my_grounding.py").write_text(
        textwrap.dedent(
            """
            import numpy as np

            def reader(atom, cameras):
                assert len(cameras) == 4
                return lambda obs: np.full(len(obs), 9.0 if "desk" in atom else -9.0)
            """
        )
    )
    monkeypatch.syspath_prepend(str(tmp_path))
    entry = _parse([{"atom": "(at ? desk)", "entry_point": "my_grounding:reader"}], "entry point test")
    bindings = [*entry, *[b for b in load_registry() if b.atom == "(opened cabinet)"]]
    g = Grounder(_model(), bindings)
    assert g.sources == ["entry point", "stages"]
    desk, _ = g.read(OBS)[0]
    assert desk.atom == "(at ? desk)" and desk.holds is True and desk.p > 0.999
    bad = _parse([{"atom": "(at ? desk)", "entry_point": "my_grounding:nothing"}], "entry point test")
    with pytest.raises(BadInput, match="cannot be loaded"):
        Grounder(_model(), bad)
    sys.modules.pop("my_grounding", None)


def test_registry_refuses_a_bad_head_flag_and_entry_point() -> None:
    with pytest.raises(BadInput, match="'head' must be true or false"):
        _parse([{"atom": "(at ? desk)", "stages": ["place-on-desk/placed"], "head": "yes"}], "t")
    with pytest.raises(BadInput, match="is not 'module:function'"):
        _parse([{"atom": "(at ? desk)", "entry_point": "no colon here"}], "t")
    with pytest.raises(BadInput, match="'home' must be true or false"):
        _parse([{"atom": "(at ? cabinet)", "stages": ["place-in-cabinet/placed"], "home": "no"}], "t")
    (seen, unseen) = _parse(
        [{"atom": "(at ? desk)", "stages": ["p/q"]}, {"atom": "(at ? cabinet)", "stages": ["p/q"], "home": False}], "t"
    )
    assert seen.home and not unseen.home


def test_train_grounding_end_to_end_resumes_and_refuses_a_changed_run(tmp_path: Path) -> None:
    config = tmp_path / "heads.yaml"
    config.write_text(
        "episodes: 1\nval_episodes: 1\nsteps: 4\ncheckpoint_every: 2\nchannels: [4, 4, 4, 4]\nhidden: 8\n"
        "calibration_trials: 1\n"
    )
    run, out = tmp_path / "run", tmp_path / "g.safetensors"
    args = ["train-grounding", "--run", str(run), "--out", str(out), "--config", str(config)]
    r = runner.invoke(app, [*args, "--json"])
    assert r.exit_code == 0, r.stderr
    summary = json.loads(r.stdout)
    assert summary["train_frames"] > 100 and set(summary["val_f1"]) == {b.atom for b in load_registry()}
    # Calibrated on the audit's kind of states of the validation objects: 17 rows x 3 + 3 tasks.
    assert summary["calibration_states"] == 54 and set(summary["calibration_f1"]) == set(summary["val_f1"])
    assert hd.load(out, CAMERAS, list(summary["val_f1"])).atoms == list(summary["val_f1"])
    # Again with more steps: no frame is recorded again, fitting continues from step 4; a run
    # recorded before the chains' fields existed (their defaults) is the same run.
    chunks = {p: p.stat().st_mtime_ns for p in run.glob("frames/*/*.npz")}
    stored = json.loads((run / "heads-config.json").read_text())
    for key in ("chains", "val_chains", "chain_every"):
        del stored[key]
    (run / "heads-config.json").write_text(json.dumps(stored))
    r = runner.invoke(app, [*args, "--steps", "6", "--json"])
    assert r.exit_code == 0, r.stderr
    assert "frames" not in r.stderr and "step 6/6" in r.stderr and "step 2/" not in r.stderr
    assert {p: p.stat().st_mtime_ns for p in run.glob("frames/*/*.npz")} == chunks
    r = runner.invoke(app, [*args, "--episodes", "2"])
    assert r.exit_code == 2 and "recorded with another episodes; pass --fresh" in " ".join(r.stderr.split())
    # Frames recorded by an earlier version of the recording code (a run without its version is
    # version 1) are not resumed either: the configuration alone would not tell them apart.
    stored = json.loads((run / "heads-config.json").read_text())
    assert stored.pop("recorder") == hd.RECORDER
    (run / "heads-config.json").write_text(json.dumps(stored))
    r = runner.invoke(app, [*args, "--json"])
    message = " ".join(r.stderr.split())
    assert r.exit_code == 2 and "recorded with another recorder (version 1; this code records version" in message
    assert "pass --fresh" in message
    config.write_text("episode: 2\n")
    r = runner.invoke(app, [*args, "--fresh"])
    assert r.exit_code == 2 and "did you mean 'episodes'" in " ".join(r.stderr.split())
    assert "Traceback" not in r.stdout + r.stderr


def test_chains_run_a_task_through_from_its_start_to_its_goal() -> None:
    from ember_tamp import paths
    from ember_tamp.planning.service import PlanningService

    cfg = hd.HeadsConfig(chains=25, val_chains=1, noisy=0.0)
    assert not [j for j in hd.jobs("train", hd.HeadsConfig()) if j.kind == "chain"]  # the default records none
    parts = [j for j in hd.jobs("train", cfg) if j.kind == "chain"]
    assert {len(j.episodes) for j in parts} == {hd.CHAIN_PART, 25 - 2 * hd.CHAIN_PART}
    for t in range(3):  # each task's episodes, every one in exactly one part
        assert [i for j in parts if j.index == t for i in j.episodes] == list(range(25))
    job = next(j for j in hd.jobs("val", cfg) if j.kind == "chain" and j.name.startswith("chain-organize-desk"))
    # Frames only where the executive grounds (chain_every out of reach): the start, at home
    # after every skill and at the run's end; with chain_ends, each skill's last frame as well.
    at_grounds = cfg.model_copy(update={"chain_every": 10**6})
    obs, labels = hd.record_chains(job, "val", at_grounds.model_copy(update={"chain_ends": True}), CAMERAS)
    assert obs.shape == (len(labels), len(CAMERAS), 64, 64, 3)
    service = PlanningService(paths.DOMAIN, paths.GOALS / "organize-desk.pddl")
    states = [frozenset(s.split("|")) for s in labels]
    assert not service.satisfies_goal(states[0]) and service.satisfies_goal(states[-1])
    assert len(set(states)) >= service.plan(states[0]).length  # a state of its own after every skill
    _, home_labels = hd.record_chains(job, "val", at_grounds, CAMERAS)
    skills_run = len(home_labels) - 2
    assert skills_run >= service.plan(states[0]).length
    assert len(labels) == len(home_labels) + skills_run  # one last frame per skill, nothing else moved
    # The last frame of a place in the cabinet, before the arm's return, has the item there.
    assert any("cabinet)" in s and "(opened cabinet)" in s for s in labels[1:-1:2])
    # Skills run to their scripts' ends (as under a learned grounding) still reach the goal, later.
    script = at_grounds.model_copy(update={"chain_stop": "script"})
    _, script_labels = hd.record_chains(job, "val", script.model_copy(update={"chain_every": 4}), CAMERAS)
    _, truth_labels = hd.record_chains(job, "val", at_grounds.model_copy(update={"chain_every": 4}), CAMERAS)
    assert service.satisfies_goal(frozenset(script_labels[-1].split("|")))
    assert len(script_labels) > len(truth_labels)
    # The executive runs each skill's scripted prelude (the marker's re-orientation) before it:
    # without it the oracle's insert-marker never leaves a marker in the holder.
    job = next(j for j in hd.jobs("val", cfg) if j.kind == "chain" and j.name.startswith("chain-organize-markers"))
    _, labels = hd.record_chains(job, "val", cfg, CAMERAS)
    assert any("(inserted " in s for s in labels)
    # With chain_miss every insertion is aimed beside the holder: a marker is let go there, not
    # in it, and the executive grasps it again.
    missed = cfg.model_copy(update={"chain_miss": 1.0, "chain_every": 10**6})
    _, labels = hd.record_chains(job, "val", missed, CAMERAS)
    assert not any("(inserted " in s for s in labels)
    held = [s for s in labels if "(in marker1 robot)" in s]
    assert len(held) >= 2 and any("(at marker1 " in s for s in labels[labels.index(held[0]) + 1 :])


def test_bench_ground_reports_both_ways_beside_their_naive_baselines() -> None:
    r = runner.invoke(app, ["bench", "ground", "--json"])
    assert r.exit_code == 0, r.stderr
    report = json.loads(r.stdout)
    assert report["read_by_heads"] == report["atoms"] == len(load_registry())
    for fast, slow in (("ground_ms", "naive_ground_ms"), ("stages_ground_ms", "naive_stages_ground_ms")):
        assert report[fast] > 0 and report[slow] > 0


def test_calibrate_heads_rewrites_only_their_calibration(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    heads = _heads()
    path = tmp_path / "g.safetensors"
    platt = {a: Platt(scale=9.0) for a in heads.atoms}
    hd.save(heads.net, path, heads.atoms, CAMERAS, SPEC.sha256, TINY, platt, val_f1={heads.atoms[0]: 0.5})
    before, _ = hd._open(path)
    labels = [frozenset({"(opened left-drawer)"}), frozenset({"(opened cabinet)", "(at object1 cabinet)"})] * 4
    asked: list[tuple[object, ...]] = []

    def states(*args: object) -> tuple[np.ndarray, list[frozenset[str]]]:
        asked.append(args)
        return np.concatenate([OBS, OBS, OBS[:2]]), labels

    monkeypatch.setattr(hd, "held_out_states", states)
    r = runner.invoke(app, ["calibrate", "--heads", str(path), "--seed", "5", "--trials", "2", "--json"])
    assert r.exit_code == 0, r.stderr
    assert asked == [(CAMERAS, "val", 5, 2)] and json.loads(r.stdout)["states"] == 8
    after, meta = hd._open(path)
    assert all(torch.equal(before[k], after[k]) for k in before)  # the weights, bit for bit
    assert meta["config"]["calibration_seed"] == 5 and meta["calibration_states"] == 8
    assert "val_f1" not in meta  # it was read through the old scaling
    want, _ = hd.calibrate(hd.read(path)[0], *states(), load_registry())
    assert meta["calibration"] == {a: [p.scale, p.bias] for a, p in want.items()}
    r = runner.invoke(app, ["calibrate", "--heads", str(path), "--objects", "test"])
    assert r.exit_code == 2 and "Traceback" not in r.stdout + r.stderr
