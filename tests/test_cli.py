"""`ember-tamp plan` and its bad-input handling, through typer's CliRunner."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from catalog import DOMAIN, ROOT, UNSOLVABLE, Case, big_problem, problem
from typer.testing import CliRunner

from ember_tamp.cli import app
from ember_tamp.errors import nearest_file

runner = CliRunner()


def plan(*args: str) -> tuple[int, str, str]:
    result = runner.invoke(app, ["plan", *args])
    return result.exit_code, result.stdout, result.stderr


def test_plan_json() -> None:
    code, stdout, _ = plan("--goal", "goals/rearrange.pddl", "--json")
    assert code == 0
    payload = json.loads(stdout)
    assert payload["length"] == 12 and payload["unique_skills"] == 12
    assert payload["planner"] == "pyperplan" and payload["optimal"] is True
    assert payload["plan"][0]["action"].startswith("open-") and payload["plan"][0]["args"] == ["robot"]
    assert {"parse", "search", "validate", "wall"} <= set(payload["seconds"])


def test_plan_table() -> None:
    code, stdout, _ = plan("--goal", "goals/organize-desk.pddl")
    assert code == 0
    assert "organize-desk: 8 skills, 4 unique" in stdout
    assert "place-in-cabinet" in stdout and "close-cabinet" in stdout


def test_plan_fast_downward() -> None:
    code, stdout, _ = plan("--goal", "goals/organize-markers.pddl", "--planner", "fast-downward", "--json")
    assert code == 0 and json.loads(stdout)["length"] == 10


def test_plan_works_from_another_directory(tmp_path: Path) -> None:
    """The default --domain and a repo-relative --goal resolve against the repository root."""
    result = subprocess.run(
        [sys.executable, "-m", "ember_tamp", "plan", "--goal", "goals/rearrange.pddl", "--json"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        check=False,
    )
    assert result.returncode == 0, result.stderr
    assert json.loads(result.stdout)["length"] == 12


def test_plan_imports_neither_torch_nor_pybullet() -> None:
    code = (
        "import sys; from typer.testing import CliRunner; from ember_tamp.cli import app; "
        "r = CliRunner().invoke(app, ['plan', '--goal', 'goals/rearrange.pddl', '--json']); assert r.exit_code == 0; "
        "print(sorted(m for m in ('torch', 'pybullet') if m in sys.modules))"
    )
    result = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, check=True)
    assert result.stdout.strip() == "[]"


@pytest.mark.parametrize("case", UNSOLVABLE, ids=lambda c: c.name)
def test_unsolvable_exit_3(case: Case, tmp_path: Path) -> None:
    code, _, stderr = plan("--goal", str(case.write(tmp_path)))
    assert code == 3
    assert "unsolvable" in stderr
    for atom in case.unreachable:
        assert atom in stderr


def test_unsolvable_json(tmp_path: Path) -> None:
    case = UNSOLVABLE[0]
    code, stdout, _ = plan("--goal", str(case.write(tmp_path)), "--json")
    assert code == 3
    assert json.loads(stdout)["error"]["unreachable"] == list(case.unreachable)


def test_timeout_exit_4(tmp_path: Path) -> None:
    path = tmp_path / "big.pddl"
    path.write_text(big_problem())
    code, _, stderr = plan("--goal", str(path), "--timeout", "0.2")
    assert code == 4
    assert "time limit of 0.2 s" in stderr


GOOD = problem("p", "object1 - item", "(at object1 desk)", "(at object1 cabinet)")

# (name, problem text or bytes, domain text or None, substrings the message must contain)
BAD_INPUTS: list[tuple[str, str | bytes, str | None, tuple[str, ...]]] = [
    ("empty", "", None, ("is empty",)),
    ("whitespace", "  \n\n ", None, ("is empty",)),
    ("binary", b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR", None, ("not a text file",)),
    ("not-utf8", b"(define (problem p)\n\xff\xfe)", None, ("not UTF-8", ":2:")),
    (
        "unclosed",
        GOOD.replace("(:goal (and (at object1 cabinet))))", "(:goal (and (at object1 cabinet)))"),
        None,
        ("unbalanced parentheses", ":1:", "never closed"),
    ),
    (
        "extra-close",
        GOOD.replace("(:init (at object1 desk))", "(:init (at object1 desk)))"),
        None,
        ("unbalanced parentheses", ":3:", "closes the whole definition", "more follows on line 4"),
    ),
    (
        "unknown-predicate",
        GOOD.replace("(at object1 cabinet)", "(att object1 cabinet)"),
        None,
        ("unknown predicate 'att'", ":4:", "did you mean 'at'"),
    ),
    (
        "unknown-type",
        GOOD.replace("object1 - item", "object1 - itme"),
        None,
        ("unknown type 'itme'", ":2:", "did you mean 'item'"),
    ),
    (
        "unknown-object",
        GOOD.replace("(at object1 cabinet)", "(at object2 cabinet)"),
        None,
        ("unknown object 'object2'", ":4:", "did you mean 'object1'"),
    ),
    (
        "unknown-location",
        GOOD.replace("(at object1 cabinet)", "(at object1 cabinett)"),
        None,
        ("unknown object 'cabinett'", "did you mean 'cabinet'"),
    ),
    (
        "wrong-arity",
        GOOD.replace("(at object1 cabinet)", "(at object1)"),
        None,
        ("has 1 argument(s)", "(at ?o - item ?l - location)", ":4:"),
    ),
    (
        "wrong-type",
        GOOD.replace("(at object1 cabinet)", "(at object1 robot)"),
        None,
        ("robot is a robot", "expects a location"),
    ),
    (
        "other-domain",
        GOOD.replace("(:domain ember)", "(:domain blocksworld)"),
        None,
        ("for domain 'blocksworld'", "defines 'ember'", ":1:"),
    ),
    ("empty-goal", GOOD.replace("(:goal (and (at object1 cabinet)))", "(:goal (and))"), None, ("goal is empty",)),
    ("no-goal", GOOD.replace("(:goal (and (at object1 cabinet)))", ""), None, ("expected one goal formula",)),
    (
        "disjunctive-goal",
        GOOD.replace("(and (at object1 cabinet))", "(or (at object1 cabinet) (at object1 desk))"),
        None,
        ("(or ...) here is outside STRIPS goals",),
    ),
    ("domain-as-problem", DOMAIN.read_text(), None, ("this is a domain file, not a problem",)),
    (
        "bad-domain",
        GOOD,
        DOMAIN.read_text().replace("(at ?o desk)", "(att ?o desk)"),
        ("unknown predicate 'att'", "ember.pddl:"),
    ),
    ("bad-domain-parens", GOOD, DOMAIN.read_text() + ")", ("unbalanced parentheses", "closes the whole definition")),
]


@pytest.mark.parametrize("name,text,domain_text,expected", BAD_INPUTS, ids=[b[0] for b in BAD_INPUTS])
def test_bad_input_exit_2(
    name: str, text: str | bytes, domain_text: str | None, expected: tuple[str, ...], tmp_path: Path
) -> None:
    goal = tmp_path / f"{name}.pddl"
    goal.write_bytes(text if isinstance(text, bytes) else text.encode())
    args = ["--goal", str(goal)]
    if domain_text is not None:
        domain = tmp_path / "ember.pddl"
        domain.write_text(domain_text)
        args += ["--domain", str(domain)]
    code, stdout, stderr = plan(*args)
    assert code == 2, stderr
    assert "Traceback" not in stdout + stderr
    message = " ".join(stderr.split())  # rich may wrap long lines
    for part in expected:
        assert part in message, message


def test_missing_files(tmp_path: Path) -> None:
    code, _, stderr = plan("--goal", str(tmp_path / "nope.pddl"))
    assert code == 2 and "no such problem file" in stderr
    code, _, stderr = plan("--goal", "goals/rearrange.pddl", "--domain", str(tmp_path / "nope.pddl"))
    assert code == 2 and "no such domain file" in stderr
    code, _, stderr = plan("--goal", str(tmp_path))
    assert code == 2 and "found a directory" in stderr


def test_a_missing_file_names_the_nearest_one(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(ROOT)
    for goal in ("organize-desk", "goals/organise-desk.pddl"):
        code, _, stderr = plan("--goal", goal)
        assert code == 2 and "did you mean 'goals/organize-desk.pddl'" in " ".join(stderr.split()), stderr
    code, _, stderr = plan("--goal", "goals/rearrange.pddl", "--domain", "domain/embr.pddl")
    assert code == 2 and "did you mean 'domain/ember.pddl'" in " ".join(stderr.split()), stderr
    # Nothing near: no hint, rather than a wrong one.
    code, _, stderr = plan("--goal", str(tmp_path / "nope.pddl"))
    assert code == 2 and "did you mean" not in stderr
    (tmp_path / "run").mkdir()
    (tmp_path / "run" / "model.safetensors").write_bytes(b"")
    assert nearest_file(tmp_path / "run" / "model.safetensor") == str(tmp_path / "run" / "model.safetensors")
    assert nearest_file(tmp_path / "run" / "weights.safetensors") is None


def test_unknown_planner() -> None:
    code, stdout, stderr = plan("--goal", "goals/rearrange.pddl", "--planner", "fastdownward", "--json")
    assert code == 2
    assert "did you mean 'fast-downward'" in stderr
    assert json.loads(stdout)["error"]["kind"] == "bad-input"


def test_every_problem_reported_at_once(tmp_path: Path) -> None:
    text = GOOD.replace("(at object1 desk)", "(att object1 desk)").replace(
        "(at object1 cabinet)", "(at object7 cabinet)"
    )
    goal = tmp_path / "two.pddl"
    goal.write_text(text)
    code, stdout, _ = plan("--goal", str(goal), "--json")
    assert code == 2
    problems = json.loads(stdout)["error"]["problems"]
    assert [(p["line"], p["hint"]) for p in problems] == [(3, "at"), (4, "object1")]


def test_threads_option_sets_torchs_threads_for_the_command(monkeypatch: pytest.MonkeyPatch) -> None:
    import torch

    before = torch.get_num_threads()
    for var in ("OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        monkeypatch.setenv(var, "4")  # whatever it was comes back after the test
    try:
        result = runner.invoke(app, ["--threads", "1", "plan", "--goal", "goals/rearrange.pddl", "--json"])
        assert result.exit_code == 0, result.output
        assert torch.get_num_threads() == 1
        assert os.environ["OMP_NUM_THREADS"] == "1"  # for torch loaded after the option, by the command
        bad = runner.invoke(app, ["--threads", "0", "plan", "--goal", "goals/rearrange.pddl"])
        assert bad.exit_code == 2
    finally:
        torch.set_num_threads(before)
