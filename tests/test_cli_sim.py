"""`ember-tamp render`, `examples`, `eval skills`, `bench sim` and `bench mpc`'s searches, through typer's CliRunner."""

from __future__ import annotations

import json
from pathlib import Path

import imageio.v3 as iio
import yaml
from typer.testing import CliRunner

from ember_tamp import paths
from ember_tamp.cli import app
from ember_tamp.observation import read_frame

runner = CliRunner()


def invoke(*args: str) -> tuple[int, str, str]:
    result = runner.invoke(app, list(args))
    return result.exit_code, result.stdout, result.stderr


def test_render_json(tmp_path: Path) -> None:
    frame, view = tmp_path / "frame.png", tmp_path / "view.png"
    code, stdout, stderr = invoke(
        "render", "--task", "rearrange", "--seed", "3", "--out", str(frame), "--view", str(view), "--json"
    )
    assert code == 0, stderr
    payload = json.loads(stdout)
    assert payload["cameras"] == ["wrist", "left-shoulder", "right-shoulder", "left-waist"]
    assert payload["ground_truth"]["atoms"] == [
        "(at object1 desk)",
        "(at object2 left-drawer)",
        "(at object3 right-drawer)",
    ]
    assert iio.imread(frame).shape == (64, 256, 3)
    assert iio.imread(view).shape[2] == 3
    obs, notes = read_frame(frame, 4)
    assert obs.shape == (4, 64, 64, 3) and notes == []


def test_render_camera_subset(tmp_path: Path) -> None:
    frame = tmp_path / "f.png"
    code, stdout, _ = invoke(
        "render", "--task", "open-cabinet", "--cameras", "left-shoulder,right-waist", "--out", str(frame), "--json"
    )
    assert code == 0
    assert json.loads(stdout)["cameras"] == ["left-shoulder", "right-waist"]
    assert iio.imread(frame).shape == (64, 128, 3)


def test_render_bad_input(tmp_path: Path) -> None:
    code, _, stderr = invoke("render", "--task", "rearange", "--out", str(tmp_path / "x.png"))
    assert code == 2 and "did you mean 'rearrange'" in stderr
    code, _, stderr = invoke(
        "render", "--task", "rearrange", "--cameras", "wrist,left-sholder", "--out", str(tmp_path / "x.png")
    )
    assert code == 2 and "did you mean 'left-shoulder'" in stderr
    code, _, stderr = invoke("render", "--task", "rearrange", "--objects", "tset", "--out", str(tmp_path / "x.png"))
    assert code == 2 and "did you mean 'test'" in stderr


def test_examples(tmp_path: Path) -> None:
    code, stdout, stderr = invoke(
        "examples", "--skill", "open-right-drawer", "--count", "3", "--out", str(tmp_path), "--json"
    )
    assert code == 0, stderr
    payload = json.loads(stdout)
    assert payload["examples"] == {"at-handle": 3, "handle-grasped": 3, "opened": 3}
    for stage in STAGES:
        files = sorted((tmp_path / stage).glob("*.png"))
        assert len(files) == 3
        assert read_frame(files[0], 4)[0].shape == (4, 64, 64, 3)
        meta = json.loads((tmp_path / stage / "cameras.json").read_text())
        assert meta["sources"] == {"oracle": 3, "wander": 0, "scatter": 0, "own": 0, "staged": 0}


STAGES = ("at-handle", "handle-grasped", "opened")  # open-right-drawer's


def _sources(folder: Path) -> dict[str, dict[str, int]]:
    return {s: json.loads((folder / s / "cameras.json").read_text())["sources"] for s in STAGES}


def test_examples_wander(tmp_path: Path) -> None:
    """With --wander the final stage's examples include frames of the arm moving on after the
    success (the drawer still open); the gripper-pose stages keep the oracle's frames only."""
    code, _, stderr = invoke(
        "examples", "--skill", "open-right-drawer", "--count", "3", "--wander", "30", "--out", str(tmp_path)
    )
    assert code == 0, stderr
    sources = _sources(tmp_path)
    assert sources["at-handle"] == {"oracle": 3, "wander": 0, "scatter": 0, "own": 0, "staged": 0}
    assert sources["opened"]["wander"] > 0 and sum(sources["opened"].values()) == 3


def test_examples_scatter(tmp_path: Path) -> None:
    """With --scatter part of the final stage's examples are photographed in the states random
    actions reach from any skill's start (where the success holds), the rest the oracle's."""
    code, _, stderr = invoke(
        "examples", "--skill", "open-right-drawer", "--count", "4", "--scatter", "2", "--out", str(tmp_path)
    )
    assert code == 0, stderr
    sources = _sources(tmp_path)
    assert sources["at-handle"] == {"oracle": 4, "wander": 0, "scatter": 0, "own": 0, "staged": 0}
    assert sources["opened"] == {"oracle": 2, "wander": 0, "scatter": 2, "own": 0, "staged": 0}


def test_examples_staged(tmp_path: Path) -> None:
    """With --staged each stage's examples come from the skill's own starts after random actions
    (where the stage holds by itself) and the final one is staged where it does not (the drawer
    set open with the arm where it is); the oracle's frames fill the rest."""
    code, _, stderr = invoke(
        "examples", "--skill", "open-right-drawer", "--count", "4", "--staged", "3", "--out", str(tmp_path)
    )
    assert code == 0, stderr
    sources = _sources(tmp_path)
    for stage in STAGES:
        assert sum(sources[stage].values()) == 4
        assert sources[stage]["wander"] == sources[stage]["scatter"] == 0
        if stage != "opened":
            assert sources[stage]["staged"] == 0
    assert sources["opened"]["own"] + sources["opened"]["staged"] == 3 and sources["opened"]["oracle"] == 1


def test_examples_unknown_skill() -> None:
    code, _, stderr = invoke("examples", "--skill", "open-drawer")
    assert code == 2 and "unknown skill" in stderr


def test_examples_bad_stage_condition(tmp_path: Path) -> None:
    """A ``when`` line outside sim/stages.py's vocabulary is refused before anything renders,
    with the file, the line and the closest condition."""
    text = (paths.SKILLS / "open-right-drawer.yaml").read_text()
    bad = text.replace("near-handle right-drawer", "neer-handle right-drawer").replace(
        "holds (opened right-drawer)", "past right-drawer far"
    )
    (tmp_path / "open-right-drawer.yaml").write_text(bad)
    code, _, stderr = invoke("examples", "--skill", "open-right-drawer", "--skills", str(tmp_path), "--count", "1")
    assert code == 2, stderr
    assert "unknown stage condition 'neer-handle'" in stderr and "near-handle" in stderr
    assert "Q a number" in stderr
    lines = bad.splitlines()
    assert f":{lines.index('  - neer-handle right-drawer') + 1}" in stderr


def test_eval_skills_oracle_json() -> None:
    code, stdout, stderr = invoke(
        "eval",
        "skills",
        "--executor",
        "oracle",
        "--trials",
        "2",
        "--rows",
        "close-right-drawer,grasp-from-desk/single",
        "--objects",
        "test",
        "--seed",
        "1",
        "--json",
    )
    assert code == 0, stderr
    payload = json.loads(stdout)
    assert set(payload["oracle"]) == {"close-right-drawer", "grasp-from-desk/single"}
    for row in payload["oracle"].values():
        assert row["trials"] == 2 and 0 <= row["successes"] <= 2


def test_eval_skills_random_reference_needs_no_weights_and_is_seeded() -> None:
    """`--methods random`: uniformly random actions from the rows' seeded starts, judged by the truth."""
    args = ("eval", "skills", "--methods", "random", "--trials", "3", "--rows", "place-on-desk,open-cabinet")
    code, stdout, stderr = invoke(*args, "--weights", "nowhere.safetensors", "--json")
    assert code == 0, stderr
    payload = json.loads(stdout)["random"]
    assert payload["open-cabinet"] == {"successes": 0, "trials": 3}, "random motion does not open the door"
    assert payload["place-on-desk"]["successes"] >= 1, "an item held above the desk is dropped onto it"
    assert json.loads(invoke(*args, "--json")[1])["random"] == payload, "the same seeded trials"
    code, _, stderr = invoke(*args, "--skill", "open-cabinet")
    assert code == 2 and "random runs the rows' own starts" in stderr
    code, _, stderr = invoke("eval", "tasks", "--methods", "random", "--trials", "1")
    assert code == 2 and "unknown executor 'random'" in stderr


def test_a_test_trial_is_not_a_validation_trial_on_rows_without_objects() -> None:
    """An open or close row's start holds no objects: only the seed tells its val and test trials apart."""
    import numpy as np
    import pybullet

    from ember_tamp.evaluation import run_random, trial_seed, trial_world
    from sim import samplers

    assert trial_seed(0, 14, 3, "val") == [0, 14, 3] == trial_seed(0, 14, 3, "train"), "validation seeds as measured"
    ends = {}
    for split in ("val", "test", "test"):
        with trial_world("close-left-drawer", 3, split, 0, None) as (scene, start, seed):
            assert start.action == "close-left-drawer"
            assert seed == trial_seed(0, samplers.SKILL_ROWS.index("close-left-drawer"), 3, split)
            run_random(scene, 5, seed)
            ends.setdefault(split, []).append(scene.ee_pose()[0])
        assert not pybullet.isConnected(scene.client), "the trial's world is closed with its block"
    assert np.allclose(ends["test"][0], ends["test"][1]), "a test trial is seeded"
    assert not np.allclose(ends["val"][0], ends["test"][0]), "and is not the validation trial"


def test_eval_skills_bad_input() -> None:
    code, _, stderr = invoke("eval", "skills", "--methods", "embr", "--trials", "1", "--rows", "open-cabinet")
    assert code == 2 and "unknown executor" in stderr and "did you mean 'ember'" in stderr
    code, _, stderr = invoke("eval", "skills", "--weights", "nowhere.safetensors", "--rows", "open-cabinet")
    assert code == 2 and "ember-tamp train --all" in stderr
    code, _, stderr = invoke("eval", "skills", "--methods", "oracle", "--mpc", "slow", "--rows", "open-cabinet")
    assert code == 2 and "--mpc: unknown MPC mode" in stderr
    code, _, stderr = invoke("eval", "skills", "--methods", "oracle", "--mpc", "fast,L=0", "--rows", "open-cabinet")
    assert code == 2 and "--mpc: L='0'" in stderr and "Traceback" not in stderr
    code, _, stderr = invoke("eval", "skills", "--methods", "oracle", "--stop", "n=0", "--rows", "open-cabinet")
    assert code == 2 and "--stop: unknown stop rule 'n=0'" in stderr and "did you mean 'n=3'" in stderr
    code, _, stderr = invoke("eval", "skills", "--rows", "grasp-from-desk")
    assert code == 2 and "did you mean 'grasp-from-desk/" in stderr


def test_bench_sim_runs() -> None:
    code, stdout, stderr = invoke("bench", "sim", "--steps", "10", "--workers", "1", "--json")
    assert code == 0, stderr
    report = json.loads(stdout)
    assert report["control_steps_per_s"] > 0 and report["naive_control_steps_per_s"] > 0


def test_bench_mpc_times_each_search_the_skills_ask_for(tmp_path: Path) -> None:
    """The searches `bench mpc` times the fast step at: every (m0, L) the skills' YAML set, as a run merges them."""
    from ember_tamp.bench.mpc import shipped_searches
    from ember_tamp.learning.config import LearnerConfig

    cfg = LearnerConfig()
    assert (150, 5) in shipped_searches(cfg)  # the paper's search: close-right-drawer sets neither
    spec = yaml.safe_load((paths.SKILLS / "close-right-drawer.yaml").read_text())
    spec["mpc"] = {**spec.get("mpc", {}), "m0": 64, "L": 4}
    mine = tmp_path / "close-right-drawer.yaml"
    mine.write_text(yaml.safe_dump(spec))
    assert (64, 4) in shipped_searches(cfg, mine) and (64, 4) not in shipped_searches(cfg)


def test_train_set_overrides_the_yaml_and_names_a_bad_setting(tmp_path: Path) -> None:
    """`train --set NAME=VALUE` is the YAML's line on a command line; a misspelt or nested one exits 2, nothing run."""
    from ember_tamp.learning.config import LearnerConfig

    base, drawn = tmp_path / "base.yaml", tmp_path / "drawn.yaml"
    base.write_text("hidden: 32\nmax_trajectories: 120\n")
    drawn.write_text("hidden: 32\nmax_trajectories: 300\ndraw: 1\n")
    over = LearnerConfig.load(base).with_settings(["draw=1", "max_trajectories=200,max_trajectories=300"])
    assert over == LearnerConfig.load(drawn), "the later setting wins, each parsed as the YAML's"
    run = str(tmp_path / "r")
    code, _, stderr = invoke("train", "--skill", "close-left-drawer", "--run", run, "--set", "drw=1")
    assert code == 2 and "'drw' is not a setting" in stderr and "did you mean 'draw'?" in stderr
    for nested in ("mpc=fast", "mpc.L=2"):
        code, _, stderr = invoke("train", "--skill", "close-left-drawer", "--run", run, "--set", nested)
        assert code == 2 and "'mpc' is a group of settings" in stderr and "YAML" in stderr
    code, _, stderr = invoke("train", "--skill", "close-left-drawer", "--run", run, "--set", "draw=-1")
    assert code == 2 and "draw='-1'" in stderr and "greater than or equal to 0" in " ".join(stderr.split())
    code, _, stderr = invoke(
        "train", "--skill", "close-left-drawer", "--run", run, "--set", "cue=rare-colour,schedule=joint"
    )
    assert code == 2 and "cue needs schedule: frozen-latent" in " ".join(stderr.split()), "settings checked together"
    assert not (tmp_path / "r").exists(), "refused before the run was made"


def test_train_dataset_bad_input(tmp_path: Path) -> None:
    """`train --dataset` refuses, with exit 2, a method without networks of its own and a missing dataset."""
    no_vae, bee = tmp_path / "no-vae.yaml", tmp_path / "bee.yaml"
    no_vae.write_text("method: ember-no-vae\ndataset_updates: 1\n")
    bee.write_text("method: bee\ndataset_updates: 1\n")
    code, _, stderr = invoke("train", "--all", "--config", str(bee), "--run", str(tmp_path / "r"), "--dataset", "x")
    assert code == 2 and "runs on EMBER's weights" in stderr
    code, _, stderr = invoke("train", "--all", "--run", str(tmp_path / "r"), "--dataset", str(tmp_path / "nowhere"))
    assert code == 2 and "frozen latent" in stderr, "EMBER is refitted on a frozen latent only"
    args = ("train", "--all", "--config", str(no_vae), "--run", str(tmp_path / "r"), "--dataset", str(tmp_path / "x"))
    code, _, stderr = invoke(*args)
    assert code == 2 and "no data/manifest.jsonl" in stderr
    code, _, stderr = invoke(*args, "--pretrained-from", str(tmp_path / "y"))
    assert code == 2 and "pick one" in stderr
    run = tmp_path / "ember"
    run.mkdir()
    (run / "progress.json").write_text("{}")
    code, _, stderr = invoke(
        "train", "--all", "--config", str(no_vae), "--run", str(run), "--dataset", str(run), "--fresh"
    )
    assert code == 2 and "another run" in stderr and (run / "progress.json").exists(), (
        "--fresh deleted the dataset's run"
    )
