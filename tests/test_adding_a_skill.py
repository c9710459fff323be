"""docs/adding-a-skill.md, end to end: a new PDDL action, its examples, its YAML, check, train, plan."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
from catalog import DOMAIN, ROOT
from typer.testing import CliRunner

from ember_tamp.cli import app
from ember_tamp.observation import tile, write_image
from sim import samplers
from sim.scene import DeskScene

runner = CliRunner()

NUDGE = """
  ; A new skill: push the open left drawer shut with the back of the hand.
  (:action nudge-left-drawer
    :parameters (?r - robot)
    :precondition (and (opened left-drawer) (not (grasped ?r)))
    :effect (not (opened left-drawer)))
"""

SKILL_YAML = """name: nudge-left-drawer
action: nudge-left-drawer
description: Push the open left drawer shut.
rows: [close-left-drawer]        # start like close-left-drawer: the left drawer open
examples: {examples}
stages:
  - name: shut
    description: the left drawer shut
    when: [shut left-drawer]
"""

TINY = """z_dim: 8
channels: [8, 16, 16, 16]
hidden: 32
head_layers: 3
H_train: 5
J: 2
batch_size: 4
mpc: {m0: 6, m1: 6, L: 2}
min_trajectories: 1
window: 1
max_trajectories: 2
"""


def test_adding_a_skill_end_to_end(tmp_path: Path) -> None:
    # 1. The PDDL action, in a copy of the domain (here it replaces close-left-drawer).
    text = DOMAIN.read_text()
    start = text.index("  ; Skill 13 of the paper's Table 1")
    end = text.index("  ; Skill 12 of the paper's Table 1")
    domain = tmp_path / "domain.pddl"
    domain.write_text(text[:start] + NUDGE.lstrip("\n") + "\n" + text[end:])
    # 2. Example images of its one stage, from "the user's camera" (here: rendered shut drawers).
    examples = tmp_path / "examples" / "shut"
    with DeskScene() as scene:
        for i in range(4):
            samplers.sample_skill(scene, "open-left-drawer", np.random.default_rng(i), "train")  # starts shut
            write_image(examples / f"{i}.png", tile(scene.render()))
    # 3. Its skills/<name>.yaml, beside the other skills (without close-left-drawer's).
    skills = tmp_path / "skills"
    shutil.copytree(ROOT / "skills", skills, ignore=shutil.ignore_patterns("examples", "close-left-drawer.yaml"))
    (skills / "nudge-left-drawer.yaml").write_text(SKILL_YAML.format(examples=tmp_path / "examples"))
    # 4. ember-tamp check: the domain, the grounding registry and the skills agree.
    r = runner.invoke(app, ["check", "--domain", str(domain), "--skills", str(skills), "--json"])
    assert r.exit_code == 0, r.stdout + r.stderr
    assert json.loads(r.stdout)["problems"] == []
    # 5. ember-tamp train --skill nudge-left-drawer (a tiny configuration).
    config = tmp_path / "tiny.yaml"
    config.write_text(TINY)
    r = runner.invoke(
        app,
        [
            "train",
            "--skill",
            "nudge-left-drawer",
            "--config",
            str(config),
            "--run",
            str(tmp_path / "run"),
            "--skills",
            str(skills),
            "--domain",
            str(domain),
            "--json",
        ],
    )
    assert r.exit_code == 0, r.stdout + r.stderr
    summary = json.loads(r.stdout)["skills"]["nudge-left-drawer"]
    assert summary["trajectories"] >= 1 and summary["done"]
    # Another draw of the same recipe is `--set draw=1` in a run of its own: this run refuses it.
    again = ["train", "--skill", "nudge-left-drawer", "--config", str(config), "--run", str(tmp_path / "run"),
             "--skills", str(skills), "--domain", str(domain), "--set", "draw=1"]  # fmt: skip
    r = runner.invoke(app, again)
    assert r.exit_code == 2 and "differs in draw" in r.stderr and "--set" in r.stderr, r.stderr
    # ... and evaluate it from its row's starts, judged by its own action's effects.
    weights = tmp_path / "run" / "model.safetensors"
    r = runner.invoke(
        app,
        ["eval", "skills", "--skill", "nudge-left-drawer", "--skills", str(skills), "--domain", str(domain),
         "--weights", str(weights), "--trials", "1", "--objects", "val", "--log", str(tmp_path / "log.jsonl"),
         "--json"],
    )  # fmt: skip
    assert r.exit_code == 0, r.stdout + r.stderr
    context = json.loads((tmp_path / "log.jsonl").read_text().splitlines()[0])["context"]
    assert context["skill"] == "nudge-left-drawer" and context["skills"] == str(skills), "not mixed with other logs"
    (key, result), *others = json.loads(r.stdout)["ember"].items()
    assert key == "nudge-left-drawer@close-left-drawer" and result["trials"] == 1 and not others
    # Another search, nothing retrained (the horizon a YAML's `mpc: {L: 2}` would then keep).
    r = runner.invoke(
        app,
        ["eval", "skills", "--skill", "nudge-left-drawer", "--skills", str(skills), "--domain", str(domain),
         "--weights", str(weights), "--trials", "1", "--objects", "val", "--log", str(tmp_path / "log.jsonl"),
         "--mpc", "L=2", "--json"],
    )  # fmt: skip
    assert r.exit_code == 0, r.stdout + r.stderr
    trials = [json.loads(line) for line in (tmp_path / "log.jsonl").read_text().splitlines()]
    assert [t["context"]["mpc"] for t in trials] == [None, {"L": 2}], "a trial of its own, not the first one's"
    r = runner.invoke(
        app, ["eval", "skills", "--skill", "nudge-left-drawr", "--skills", str(skills), "--weights", str(weights)]
    )
    assert r.exit_code == 2 and "nudge-left-drawer" in r.stderr
    # 6. Use it in a goal.
    goal = tmp_path / "goal.pddl"
    goal.write_text("""(define (problem shut-it) (:domain ember)
  (:objects robot - robot) (:init (opened left-drawer)) (:goal (not (opened left-drawer))))""")
    r = runner.invoke(app, ["plan", "--goal", str(goal), "--domain", str(domain), "--json"])
    assert r.exit_code == 0, r.stderr
    assert json.loads(r.stdout)["plan"] == [{"action": "nudge-left-drawer", "args": ["robot"]}]


def test_check_names_a_skill_the_domain_lacks(tmp_path: Path) -> None:
    skills = tmp_path / "skills"
    shutil.copytree(ROOT / "skills", skills, ignore=shutil.ignore_patterns("examples"))
    (skills / "nudge-left-drawer.yaml").write_text(SKILL_YAML.format(examples=tmp_path))
    r = runner.invoke(app, ["check", "--skills", str(skills)])
    assert r.exit_code == 2
    assert "nudge-left-drawer" in r.stderr and "does not have" in " ".join(r.stderr.split())


def test_a_skill_file_given_alone_replaces_that_skill_of_the_shipped_folder(tmp_path: Path) -> None:
    from ember_tamp.skillspec import load_skills, skill_sources

    shipped = load_skills()
    variant = tmp_path / "insert-marker.yaml"
    variant.write_text((ROOT / "skills" / "insert-marker.yaml").read_text() + "mpc:\n  gripper_keep: 0.9\n")
    assert skill_sources(variant) == (ROOT / "skills", variant)
    skills = load_skills(variant)
    assert set(skills) == set(shipped), "every shipped skill, that one replaced"
    assert (
        skills["insert-marker"].mpc == {"gripper_keep": 0.9}
        and shipped["insert-marker"].mpc != skills["insert-marker"].mpc
    )
    assert skills["close-cabinet"] == shipped["close-cabinet"]
    # A folder given is read alone; a file after it replaces its skill there.
    folder = tmp_path / "two"
    folder.mkdir()
    shutil.copy(ROOT / "skills" / "open-cabinet.yaml", folder)
    assert set(load_skills(folder)) == {"open-cabinet"}
    assert set(load_skills([folder, variant])) == {"open-cabinet", "insert-marker"}
    r = runner.invoke(app, ["check", "--skills", str(variant), "--json"])
    assert r.exit_code == 0 and json.loads(r.stdout)["problems"] == []
    r = runner.invoke(app, ["check", "--skills", str(tmp_path / "nothing.yaml")])
    assert r.exit_code == 2 and "expected a folder of <name>.yaml skill files" in " ".join(r.stderr.split())
