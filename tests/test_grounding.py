"""Grounding: the registry covers the domain, check reports every mismatch, ground reads images."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from catalog import DOMAIN, ROOT
from PIL import Image
from typer.testing import CliRunner

from ember_tamp.check import check
from ember_tamp.cli import app
from ember_tamp.grounding import calibration
from ember_tamp.grounding.belief import revise
from ember_tamp.grounding.calibration import calibration_path
from ember_tamp.grounding.grounder import Grounder, Reading, literal_probability
from ember_tamp.grounding.registry import Binding, load_registry, stage_keys
from ember_tamp.learning import checkpoint
from ember_tamp.learning.config import LearnerConfig
from ember_tamp.learning.models import EmberModel
from ember_tamp.planning.domain import load_domain
from ember_tamp.triallog import file_sha256

runner = CliRunner()
SPEC = load_domain(DOMAIN)
TINY = LearnerConfig(z_dim=8, channels=(8, 16, 16, 16), hidden=32, head_layers=3)


@pytest.fixture(scope="module")
def weights(tmp_path_factory: pytest.TempPathFactory) -> Path:
    model = EmberModel(TINY)
    for s in stage_keys(load_registry()):
        model.add_stage(s)
    path = tmp_path_factory.mktemp("w") / "tiny.safetensors"
    checkpoint.save(model, path, SPEC.sha256)
    return path


def invoke(*args: str) -> tuple[int, str, str]:
    r = runner.invoke(app, list(args))
    return r.exit_code, r.stdout, r.stderr


def test_shipped_domain_is_fully_bound() -> None:
    domain, findings = check()
    assert findings == []
    bound = {b.predicate for b in load_registry()}
    assert bound == set(domain.predicates)
    code, stdout, _ = invoke("check", "--json")
    assert code == 0 and json.loads(stdout)["problems"] == []


def test_check_reports_every_problem_at_once(tmp_path: Path) -> None:
    text = DOMAIN.read_text()
    text = text.replace("(inserted ?m - marker))", "(inserted ?m - marker)\n    (charged ?r - robot))")
    text = text.replace(
        "  ; Skill 1 of the paper's",
        """  (:action wipe-desk :parameters (?r - robot) :precondition (and) :effect (and (charged ?r)))
  ; Skill 1 of the paper's""",
    )
    domain = tmp_path / "ember.pddl"
    domain.write_text(text)
    registry = tmp_path / "grounding.yaml"
    registry.write_text(
        (ROOT / "domain" / "grounding.yaml").read_text()
        + """
  - atom: (openned cabinet)
    stages: [open-cabinet/opened]
  - atom: (at ? cabinet desk)
    stages: [place-in-cabinet/placed]
  - atom: (opened robot)
    stages: [open-cabinet/opend]
"""
    )
    _, findings = check(domain, registry)
    problems = {(f.name, f.problem.split(",")[0].split(":")[0]) for f in findings}
    text_all = " | ".join(f"{f.name}: {f.problem} ({f.hint})" for f in findings)
    assert "charged" in text_all and "predicate with no binding" in text_all
    assert "wipe-desk" in text_all and "action with no skill" in text_all
    assert "'openned'" in text_all and "(opened)" in text_all
    assert "has 3 argument(s)" in text_all
    assert "robot is a robot; opened expects a location" in text_all
    assert "'open-cabinet/opend'" in text_all and "open-cabinet/opened" in text_all
    assert len(problems) >= 6
    code, _, stderr = invoke("check", "--domain", str(domain))
    assert code == 2 and "wipe-desk" in stderr and "charged" in stderr


def test_negated_preconditions_are_derived() -> None:
    readings = [Reading("(opened left-drawer)", 0.9, True), Reading("(grasped robot)", 0.2, False)]
    assert literal_probability("(not (opened left-drawer))", readings) == pytest.approx(0.1)
    assert literal_probability("(not (grasped robot))", readings) == pytest.approx(0.8)
    assert literal_probability("(opened left-drawer)", readings) == pytest.approx(0.9)
    # every negative precondition of the domain has a positive binding to derive it from
    bindings = load_registry()
    for action in SPEC.actions.values():
        for lit in action.preconditions:
            if not lit.positive:
                atom = (
                    "("
                    + " ".join(
                        [lit.predicate, *("robot" if a == "?r" else "?" if a.startswith("?") else a for a in lit.args)]
                    )
                    + ")"
                )
                assert any(b.atom == atom or b.matches(atom) for b in bindings), atom


def test_check_refuses_a_skill_that_stops_by_a_grounding_that_cannot_read_its_effects() -> None:
    """``mpc.stop_by: grounding`` on an action none of whose effects a binding reads is a finding."""
    from ember_tamp.check import check_stops
    from ember_tamp.skillspec import load_skills

    skills = load_skills()
    closing = skills["close-left-drawer"].model_copy(update={"mpc": {"stop_by": "grounding"}})
    bindings = [b for b in load_registry() if b.atom != "(opened left-drawer)"]
    found = check_stops(SPEC, bindings, {**skills, "close-left-drawer": closing})
    # open-left-drawer's own YAML stops by the grounding too, on the same atom
    assert sorted((f.name, f.hint) for f in found) == [
        ("close-left-drawer", "stop_by: classifier"),
        ("open-left-drawer", "stop_by: classifier"),
    ]
    assert any("no binding reads an effect of close-left-drawer" in f.problem for f in found)
    assert not check_stops(SPEC, load_registry(), skills), "the shipped skills' stops can all be read"


def test_check_names_a_skills_unknown_executor_or_prelude_and_the_closest_one() -> None:
    """A skill's YAML may name its executor and a scripted prelude; a misspelt one is a finding."""
    from ember_tamp.check import check_executors
    from ember_tamp.skillspec import load_skills

    skills = load_skills()
    assert not check_executors(skills), "the shipped skills name executors and preludes there are"
    typos = {
        "insert-marker": skills["insert-marker"].model_copy(update={"prelude": "reorient-makrer"}),
        "close-left-drawer": skills["close-left-drawer"].model_copy(update={"executor": "orcale"}),
    }
    found = check_executors({**skills, **typos})
    assert sorted((f.name, f.hint) for f in found) == [
        ("close-left-drawer", "oracle"),
        ("insert-marker", "reorient-marker"),
    ]
    assert all(f.registry == "skills" and ("not registered" in f.problem or "scripted" in f.problem) for f in found)


def test_the_effects_a_skill_may_stop_on_are_those_the_registry_can_tell() -> None:
    """mpc.stop_by: grounding reads an action's effects; a negated wildcard atom cannot be told."""
    from ember_tamp.grounding.grounder import effects_reader
    from ember_tamp.grounding.registry import effect_literals

    bindings = load_registry()
    assert effect_literals(SPEC.actions["grasp-from-desk"], bindings) == ["(in ? robot)", "(grasped robot)"]
    assert effect_literals(SPEC.actions["close-left-drawer"], bindings) == ["(not (opened left-drawer))"]
    placed = effect_literals(SPEC.actions["place-in-left-drawer"], bindings)
    assert "(at ? left-drawer)" in placed and "(not (grasped robot))" in placed
    assert "(not (in ? robot))" not in placed, "a negated wildcard atom is never read"
    for action in SPEC.actions.values():
        assert effect_literals(action, bindings), f"{action.name}: the grounding reads none of its effects"

    class Fixed:  # a grounder whose readings are fixed
        def __init__(self, bindings: list[Binding]) -> None:
            self.bindings = bindings

        def ground(self, obs: np.ndarray) -> list[Reading]:
            return [Reading("(in ? robot)", 0.9, True), Reading("(grasped robot)", 0.6, True)]

    read = effects_reader(Fixed(bindings), SPEC.actions["grasp-from-desk"])  # type: ignore[arg-type]
    assert read is not None and read(np.zeros(1)) == pytest.approx(0.6), "all of them: the smallest probability"
    unbound = [b for b in bindings if b.atom not in ("(in ? robot)", "(grasped robot)")]
    assert effects_reader(Fixed(unbound), SPEC.actions["grasp-from-desk"]) is None, "nothing to read"  # type: ignore[arg-type]


def test_belief_revision_on_a_drop_and_a_drawer_that_closed() -> None:
    belief = {
        "(in object1 robot)",
        "(grasped robot)",
        "(opened left-drawer)",
        "(at object2 left-drawer)",
        "(at object3 right-drawer)",
    }
    readings = {"(grasped robot)": False, "(in ? robot)": False, "(at ? desk)": True, "(opened left-drawer)": False}
    new, notes = revise(belief, readings)
    assert "(at object1 desk)" in new and "(in object1 robot)" not in new and "(grasped robot)" not in new
    assert "(opened left-drawer)" not in new
    assert "(at object2 left-drawer)" in new  # closed now: not observable, the belief stays
    assert "(at object3 right-drawer)" in new
    assert any("object1" in n for n in notes) and any("closed" in n for n in notes)


def test_belief_revision_when_an_item_moved_and_unknowns_change_nothing() -> None:
    belief = {"(at object1 desk)", "(opened cabinet)", "(at object2 cabinet)"}
    moved, notes = revise(belief, {"(at ? cabinet)": False, "(at ? desk)": True, "(in ? robot)": False})
    assert "(at object2 desk)" in moved and notes
    same, none = revise(belief, {"(at ? cabinet)": None, "(opened cabinet)": None})
    assert same == frozenset(belief) and none == []


def test_an_item_no_reading_places_elsewhere_keeps_its_belief() -> None:
    """Rule 4 moves an item the open cabinet no longer shows to the desk only if the desk shows one.

    The heads miss an item placed in the cabinet on a third of the places (docs/journal.md, "A
    thirty-first session"); moved to a desk that reads empty, it sent the oracle's grasp to a
    bare desk and the run stopped as stuck.
    """
    belief = {"(at object1 left-drawer)", "(opened cabinet)", "(at object2 cabinet)"}
    kept, notes = revise(belief, {"(at ? cabinet)": False, "(at ? desk)": False, "(in ? robot)": False})
    assert "(at object2 cabinet)" in kept and "(at object2 desk)" not in kept
    assert any("still believed there" in n for n in notes)
    unknown, _ = revise(belief, {"(at ? cabinet)": False, "(at ? desk)": None, "(in ? robot)": False})
    assert "(at object2 desk)" in unknown  # the desk unread: the old rule's guess stands


def test_a_marker_believed_inserted_is_unseen_while_the_left_drawer_is_shut() -> None:
    """Rule 5 reads the holder only where the cameras see it: in the left drawer, open."""
    shut = {"(inserted marker1)", "(at marker2 desk)"}
    readings = {"(inserted ?)": False, "(at ? desk)": True, "(opened left-drawer)": False}
    kept, notes = revise(shut, readings)
    assert kept == frozenset(shut) and notes == []
    fell, notes = revise(shut | {"(opened left-drawer)"}, {**readings, "(opened left-drawer)": True})
    assert "(inserted marker1)" not in fell and "(at marker1 left-drawer)" in fell
    assert any("holder" in n for n in notes)


def _frame(tmp_path: Path) -> Path:
    path = tmp_path / "frame.png"
    code, _, stderr = invoke("render", "--task", "organize-desk", "--out", str(path), "--json")
    assert code == 0, stderr
    return path


def test_ground_json(weights: Path, tmp_path: Path) -> None:
    frame = tmp_path / "frame.png"
    code, stdout, _ = invoke("render", "--task", "rearrange", "--out", str(frame), "--json")
    truth = json.loads(stdout)["ground_truth"]
    code, stdout, stderr = invoke("ground", "--image", str(frame), "--weights", str(weights), "--json")
    assert code == 0, stderr
    atoms = json.loads(stdout)["atoms"]
    names = [a["atom"] for a in atoms]
    assert names == [b.atom for b in load_registry()]
    assert json.loads(stdout)["calibration"] is None  # none beside these weights
    assert set(truth["location_level"]) <= set(names)
    read_true = {a["atom"] for a in atoms if a["holds"]}
    for a in atoms:
        assert 0 <= a["p"] <= 1 and a["holds"] == (a["p"] > 0.5)
        # seen by the frame's own readings of the doors: what lies behind a shut one is not
        door = "left-drawer" if a["atom"] == "(inserted ?)" else a["atom"].strip("()").split()[-1]
        hidden = a["atom"].startswith(("(at ?", "(inserted")) and door != "desk"
        assert a["seen"] == (not hidden or f"(opened {door})" in read_true), a
    code, stdout, _ = invoke(
        "ground", "--image", str(frame), "--weights", str(weights), "--unknown", "0.0,1.0", "--json"
    )
    assert all(a["holds"] is None for a in json.loads(stdout)["atoms"])


def test_ground_bad_images(weights: Path, tmp_path: Path) -> None:
    frame = _frame(tmp_path)
    img = Image.open(frame)
    cases: dict[str, tuple[Path, str]] = {}
    cases["missing"] = (tmp_path / "none.png", "no such image file")
    (tmp_path / "empty.png").write_bytes(b"")
    cases["empty"] = (tmp_path / "empty.png", "empty file")
    (tmp_path / "trunc.png").write_bytes(frame.read_bytes()[:200])
    cases["truncated"] = (tmp_path / "trunc.png", "truncated or corrupt")
    (tmp_path / "text.png").write_text("hello")
    cases["not an image"] = (tmp_path / "text.png", "not an image file")
    img.crop((0, 0, 192, 64)).save(tmp_path / "small.png")
    cases["wrong size"] = (tmp_path / "small.png", "expected 256×64")
    Image.fromarray(np.zeros((64, 256), np.uint16)).save(tmp_path / "grey16.png")
    cases["16-bit"] = (tmp_path / "grey16.png", "unsupported image mode")
    for name, (path, message) in cases.items():
        code, stdout, stderr = invoke("ground", "--image", str(path), "--weights", str(weights))
        assert code == 2, name
        assert message in " ".join(stderr.split()), (name, stderr)
        assert "Traceback" not in stdout + stderr
    img.convert("RGBA").save(tmp_path / "rgba.png")
    code, stdout, stderr = invoke("ground", "--image", str(tmp_path / "rgba.png"), "--weights", str(weights), "--json")
    assert code == 0 and "converted RGBA to RGB" in " ".join(stderr.split())
    assert json.loads(stdout)["notes"] == ["converted RGBA to RGB"]


def test_mismatched_checkpoints_are_refused(tmp_path: Path) -> None:
    frame = _frame(tmp_path)
    model = EmberModel(TINY)
    for s in stage_keys(load_registry()):
        model.add_stage(s)
    other_domain = tmp_path / "other.safetensors"
    checkpoint.save(model, other_domain, "0" * 64)
    code, _, stderr = invoke("ground", "--image", str(frame), "--weights", str(other_domain))
    assert code == 2 and "another version of the domain" in " ".join(stderr.split())
    few = EmberModel(TINY)
    few.add_stage("open-cabinet/opened")
    partial = tmp_path / "partial.safetensors"
    checkpoint.save(few, partial, SPEC.sha256)
    code, _, stderr = invoke("ground", "--image", str(frame), "--weights", str(partial), "--stages")
    assert code == 2 and "no classifier for stage" in " ".join(stderr.split())
    code, _, stderr = invoke("ground", "--image", str(frame), "--weights", str(tmp_path / "nope.safetensors"))
    assert code == 2 and "no trained weights" in " ".join(stderr.split())


def test_grounder_reads_a_batch_like_single_frames(weights: Path) -> None:
    g = Grounder.from_checkpoint(weights, SPEC.sha256, load_registry())
    obs = np.random.default_rng(0).integers(0, 255, (3, 4, 64, 64, 3), dtype=np.uint8)
    batch = g.read(obs)
    for i in range(3):
        assert [r.p for r in batch[i]] == pytest.approx([r.p for r in g.ground(obs[i])], abs=1e-5)


def test_eval_grounding_runs(weights: Path, tmp_path: Path) -> None:
    code, stdout, stderr = invoke(
        "eval", "grounding", "--weights", str(weights), "--trials", "1", "--errors", str(tmp_path / "errors"), "--json"
    )
    assert code == 0, stderr
    report = json.loads(stdout)
    assert report["states"] > 17 and set(report["atoms"]) == {b.atom for b in load_registry()}
    for r in report["atoms"].values():
        assert 0 <= r["f1"] <= 1 and r["judged"] > 0
    for e in report["errors"][:3]:
        assert Path(e["frame"]).exists()


def test_an_audit_leaves_only_its_own_misread_frames_in_its_folder(weights: Path, tmp_path: Path) -> None:
    """Frames an earlier audit listed in the folder are removed; anything else there is kept."""
    folder = tmp_path / "errors"
    folder.mkdir()
    (folder / "9999.png").write_bytes(b"an earlier audit's frame")
    (folder / "audit-frames.txt").write_text("9999.png\n")
    (folder / "notes.txt").write_text("a person's")
    args = ("eval", "grounding", "--weights", str(weights), "--trials", "1", "--errors", str(folder), "--json")
    code, stdout, stderr = invoke(*args)
    assert code == 0, stderr
    frames = {Path(e["frame"]).name for e in json.loads(stdout)["errors"]}
    assert {p.name for p in folder.glob("*.png")} == frames and "9999.png" not in frames
    assert set((folder / "audit-frames.txt").read_text().split()) == frames
    assert (folder / "notes.txt").read_text() == "a person's"

    code, stdout, stderr = invoke(*args)  # its own frames, listed, are replaced by the next audit's
    assert code == 0, stderr
    assert {Path(e["frame"]).name for e in json.loads(stdout)["errors"]} == frames


def test_an_audit_refuses_a_folder_with_numbered_frames_no_audit_wrote(weights: Path, tmp_path: Path) -> None:
    folder = tmp_path / "mine"
    folder.mkdir()
    (folder / "0001.png").write_bytes(b"a person's own frame")
    code, stdout, stderr = invoke(
        "eval", "grounding", "--weights", str(weights), "--trials", "1", "--errors", str(folder), "--json"
    )
    assert code == 2 and "0001.png" in stderr and "--errors" in stderr and "Traceback" not in stderr
    assert json.loads(stdout)["error"]["kind"] == "bad-input"
    assert (folder / "0001.png").read_bytes() == b"a person's own frame"


def test_audits_of_other_draws_or_heads_get_other_default_folders() -> None:
    from ember_tamp.cli import _audit_label

    heads = Path("weights/grounding.safetensors")
    labels = {
        _audit_label("val", 4, 20, None, None, 4, heads, False),
        _audit_label("val", 4, 20, None, None, 4, Path("runs/s51/heads-cm.safetensors"), False),
        _audit_label("val", 3, 20, None, None, 4, heads, False),
        _audit_label("test", 4, 20, None, None, 4, heads, False),
        _audit_label("val", 4, 20, None, None, 4, heads, True),
        _audit_label("val", 4, 20, Path("runs/base"), "open-cabinet", 4, heads, False),
        _audit_label("val", 4, 20, Path("runs/base"), None, 4, heads, False),
    }
    assert len(labels) == 7 and all("/" not in label for label in labels)


def test_eval_grounding_reads_a_training_runs_own_frames(weights: Path, tmp_path: Path) -> None:
    """--run audits the frames in a run's D against its record of the truth, every --every-th, --skill's only."""
    from ember_tamp.learning.dataset import Episode, EpisodeStore

    D = EpisodeStore(tmp_path / "run" / "data")
    frames = np.zeros((6, len(TINY.cameras), 64, 64, 3), np.uint8)
    opened = [[] for _ in range(3)] + [["(opened left-drawer)"] for _ in range(3)]
    for skill, truth in (("open-left-drawer", opened), ("close-cabinet", [["(opened cabinet)"]] * 6)):
        D.append(Episode(skill, frames, np.zeros((5, 5), np.float32), np.zeros(6, np.int16), truth))
    args = ["eval", "grounding", "--weights", str(weights), "--stages", "--errors", str(tmp_path / "e"), "--json"]
    code, stdout, stderr = invoke(*args, "--run", str(tmp_path / "run"), "--every", "1")
    assert code == 0, stderr
    report = json.loads(stdout)
    assert report["states"] == 12 and report["run"] == str(tmp_path / "run")
    assert report["atoms"]["(opened left-drawer)"]["positives"] == 3
    assert report["atoms"]["(opened cabinet)"]["positives"] == 6
    assert all(e["state"].startswith("run/") for e in report["errors"])
    # --objects does not apply to a run's own frames, so even a misspelt split is not read.
    run_args = ["--run", str(tmp_path / "run"), "--skill", "open-left-drawer", "--every", "2", "--objects", "tset"]
    code, stdout, _ = invoke(*args, *run_args)
    report = json.loads(stdout)
    assert code == 0 and report["states"] == 3  # frames 0, 2 and 4 of the one trajectory
    assert (
        report["atoms"]["(opened left-drawer)"]["positives"] == 1
        and report["atoms"]["(opened cabinet)"]["positives"] == 0
    )
    code, _, stderr = invoke(*args, "--run", str(tmp_path / "run"), "--skill", "open-left-drawr")
    assert code == 2 and "did you mean 'open-left-drawer'" in " ".join(stderr.split())
    code, _, stderr = invoke(*args, "--run", str(tmp_path / "nothing"))
    assert code == 2 and "no dataset here" in " ".join(stderr.split())
    code, _, stderr = invoke(*args, "--skill", "open-left-drawer")
    assert code == 2 and "--run" in stderr


def test_platt_scaling_recovers_a_known_map_and_only_rescales() -> None:
    rng = np.random.default_rng(0)
    logits = rng.normal(0.0, 20.0, 20_000)  # an overconfident classifier: its true log-odds are 0.25 l - 1
    labels = rng.random(logits.size) < 1 / (1 + np.exp(-(0.25 * logits - 1.0)))
    fitted = calibration.fit_platt(logits, labels)
    assert fitted.scale == pytest.approx(0.25, rel=0.1) and fitted.bias == pytest.approx(-1.0, abs=0.15)
    assert not fitted.inverted and fitted.positives == labels.sum() and fitted.judged == logits.size
    # A classifier that ranks the atom's states below the others is not turned around.
    reversed_ = calibration.fit_platt(logits, ~labels)
    assert reversed_.inverted and (reversed_.scale, reversed_.bias) == (1.0, 0.0)
    # Separable data keep a finite map that still separates them; one class keeps the identity.
    separable = calibration.fit_platt(np.array([-30.0, -20.0, 20.0, 30.0]), np.array([False, False, True, True]))
    assert np.isfinite(separable.scale) and separable.apply(-20.0) < 0 < separable.apply(20.0)
    assert calibration.fit_platt(logits, np.zeros(logits.size, bool)) == calibration.Platt(judged=logits.size)


def test_calibrate_writes_a_map_that_ground_applies_and_refuses_a_stale_one(weights: Path, tmp_path: Path) -> None:
    local = tmp_path / "tiny.safetensors"
    local.write_bytes(weights.read_bytes())
    code, _, stderr = invoke("calibrate", "--weights", str(local), "--objects", "test")
    assert (
        code == 2
        and "grade the fit on itself" in " ".join(stderr.split())
        and "did you mean 'val'" in " ".join(stderr.split())
    )
    code, stdout, stderr = invoke("calibrate", "--weights", str(local), "--trials", "1", "--json")
    assert code == 0, stderr
    written = calibration_path(local)
    doc = json.loads(written.read_text())
    assert doc["format"] == calibration.FORMAT and doc["weights_sha256"] == file_sha256(local)
    assert doc["objects"] == "val" and set(doc["atoms"]) == {b.atom for b in load_registry()}
    # ground reads the stage classifiers through the map: a bias of +50 on one atom makes it hold.
    doc["atoms"]["(opened cabinet)"] = {"scale": 1.0, "bias": 50.0}
    written.write_text(json.dumps(doc))
    frame = _frame(tmp_path)
    code, stdout, stderr = invoke("ground", "--image", str(frame), "--weights", str(local), "--stages", "--json")
    assert code == 0, stderr
    assert json.loads(stdout)["calibration"] == str(written) and json.loads(stdout)["heads"] is None
    atoms = {a["atom"]: a for a in json.loads(stdout)["atoms"]}
    assert atoms["(opened cabinet)"]["holds"] is True and atoms["(opened cabinet)"]["by"] == "stages"
    # The heads carry their own calibration: the weights' map does not move what they read.
    code, stdout, stderr = invoke("ground", "--image", str(frame), "--weights", str(local), "--json")
    assert code == 0, stderr
    atoms = {a["atom"]: a for a in json.loads(stdout)["atoms"]}
    assert atoms["(opened cabinet)"]["by"] == "heads" and atoms["(opened cabinet)"]["holds"] is False
    # The table's title says what read the atoms, naming the weights' map only where the stages read.
    code, stdout, _ = invoke("ground", "--image", str(frame), "--weights", str(local), "--stages")
    shown = " ".join(stdout.split())
    assert code == 0 and "read by the stage classifiers, calibrated by" in shown and "heads" not in shown
    code, stdout, _ = invoke("ground", "--image", str(frame), "--weights", str(local))
    shown = " ".join(stdout.split())
    assert code == 0 and "read by the grounding heads" in shown and "calibrated by" not in shown
    # The map names the weights it was fitted for; other weights, a typo'd atom, bad JSON are refused.
    cases = {
        "other weights": ({**doc, "weights_sha256": "0" * 64}, "fitted for other weights"),
        "unknown atom": ({**doc, "atoms": {"(opened cabinett)": {"scale": 1.0}}}, "did you mean '(opened cabinet)'"),
        "not a number": ({**doc, "atoms": {"(opened cabinet)": {"scale": "x"}}}, "must be finite numbers"),
        "atoms not a map": ({**doc, "atoms": [1, 2]}, "expected 'atoms' to map each atom"),
    }
    for name, (content, message) in cases.items():
        written.write_text(json.dumps(content))
        code, stdout, stderr = invoke("ground", "--image", str(frame), "--weights", str(local))
        assert code == 2 and message in " ".join(stderr.split()), (name, stderr)
        assert "Traceback" not in stdout + stderr
    written.write_text('{"format": "ember-tamp calibration 1",\n  "atoms": oops}')
    code, _, stderr = invoke("ground", "--image", str(frame), "--weights", str(local))
    assert code == 2 and f"{written}:2: not JSON" in " ".join(stderr.split())
    # The older {atom: temperature} form reads as a scale of 1 / temperature.
    assert calibration.load(_write(tmp_path / "t.json", {"(opened cabinet)": 4.0}), "", ["(opened cabinet)"]) == {
        "(opened cabinet)": calibration.Platt(scale=0.25)
    }


def _write(path: Path, doc: object) -> Path:
    path.write_text(json.dumps(doc))
    return path
