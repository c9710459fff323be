"""`ember-tamp report`: the training record, the generated tables, the plots."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from ember_tamp.report import BEGIN, END, TRAINING_BEGIN, TRAINING_END, tables, training_summary, write_tables


def _run(tmp_path: Path) -> Path:
    run = tmp_path / "run"
    run.mkdir()
    progress = {
        "_pretrain": {"trajectories": {"a": 2, "b": 2}, "updates": 10, "seconds": 1.0},
        "close-left-drawer": {
            "trajectories": 4, "done": True, "seconds": 9.0,
            "truth": [False, True, True, False], "classifier": [False, True, False, True],
        },
    }  # fmt: skip
    (run / "progress.json").write_text(json.dumps(progress))
    return run


def test_training_summary_measures_the_classifier_against_the_truth(tmp_path: Path) -> None:
    s = training_summary(_run(tmp_path))
    assert s["_pretrain"] == {"trajectories": 4, "updates": 10, "seconds": 1.0}
    d = s["close-left-drawer"]
    assert (d["true_successes"], d["believed_successes"]) == (2, 2)
    assert d["classifier_recall"] == 0.5 and d["classifier_precision"] == 0.5


def test_tables_put_ours_beside_the_paper_and_replace_only_their_block(tmp_path: Path) -> None:
    results = tmp_path / "results"
    results.mkdir()
    (results / "paper.json").write_text(json.dumps({"skills": {"open-cabinet": {"ember": 20}}, "tasks": {}}))
    (results / "skills.json").write_text(json.dumps({"ember": {"open-cabinet": {"successes": 3, "trials": 20}}}))
    text = tables(results)
    assert "| open-cabinet | 3/20 [20] |" in text
    page = tmp_path / "results.md"
    page.write_text(f"intro\n{BEGIN}\nold\n{END}\noutro\n")
    assert write_tables(results, page)
    body = page.read_text()
    assert body.startswith("intro\n") and body.endswith("outro\n") and "old" not in body and "3/20 [20]" in body


def test_the_training_record_is_read_from_the_weights_own_metadata(tmp_path: Path) -> None:
    import torch
    from safetensors.torch import save_file

    from ember_tamp.learning.checkpoint import KIND

    record = {
        "_pretrain": {"trajectories": 224, "updates": 1500, "seconds": 600.0},
        "grasp-from-desk": {"trajectories": 300, "seconds": 1200.0, "done": True, "run": "runs/desk"},
        "place-on-desk": {"trajectories": 120, "seconds": 60.0, "done": True, "classifiers_from": {"placed": "runs/p"}},
    }
    weights = tmp_path / "w.safetensors"
    save_file({"x": torch.zeros(1)}, str(weights), {"ember": json.dumps({"kind": KIND, "training": record})})
    results = tmp_path / "results"
    results.mkdir()
    skills = {"ember": {"grasp-from-desk/single": {"successes": 2, "trials": 20},
                        "grasp-from-desk/clutter": {"successes": 0, "trials": 20}}}  # fmt: skip
    (results / "skills.json").write_text(json.dumps(skills))
    page = tmp_path / "results.md"
    page.write_text(f"{TRAINING_BEGIN}\nstale\n{TRAINING_END}\n{BEGIN}\n{END}\n")
    assert write_tables(results, page, weights)
    body = page.read_text()
    assert "stale" not in body
    assert "| grasp-from-desk | `runs/desk` | 300 | 20.0 | clutter 0/20, single 2/20 |" in body
    assert "| place-on-desk | the base run; classifier `placed` from `runs/p` | 120 | 1.0 | — |" in body
    assert "| 224 | 10.0 |" in body and "| **the 2 skills** | | 420 | 21.0 | |" in body
    assert write_tables(results, page) and "grasp-from-desk | `runs/desk`" in page.read_text()  # left as it was


def test_plots_are_drawn_from_the_json(tmp_path: Path) -> None:
    pytest.importorskip("matplotlib")
    from ember_tamp.report import plot, write_training

    results = tmp_path / "results"
    results.mkdir()
    write_training(_run(tmp_path), results)
    (results / "tasks.json").write_text(json.dumps({"ember": {"rearrange": {"successes": 1, "trials": 5}}}))
    names = {p.name for p in plot(results)}
    assert names == {"training.png", "tasks.png"}
