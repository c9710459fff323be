"""The executive (Algorithm 2), the skill registry, executors' conformance, `ember-tamp run`."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from catalog import DOMAIN, ROOT, problem
from typer.testing import CliRunner

from ember_tamp.cli import app
from ember_tamp.errors import BadInput
from ember_tamp.execution.executive import DEFAULT_GROUND_AT, GROUND_AT, IDLE_ATTEMPTS, Executive, RunResult, replay
from ember_tamp.execution.executors import Executor, LearnedExecutor, OracleExecutor
from ember_tamp.execution.registry import EXECUTORS, executor_class
from ember_tamp.learning import checkpoint
from ember_tamp.learning.config import LearnerConfig
from ember_tamp.learning.models import EmberModel
from ember_tamp.learning.trainer import skill_stages
from ember_tamp.planning.domain import load_domain
from ember_tamp.planning.service import PlanningService, Step
from ember_tamp.skillspec import load_skills
from sim import samplers
from sim.scene import DeskScene

SKILLS = load_skills()
SPEC = load_domain(DOMAIN)


def run_goal(
    task: str, seed: int, perturb: str | None = None, replan: bool = True, on_record: object = None
) -> RunResult:
    service = PlanningService(DOMAIN, ROOT / "goals" / f"{task}.pddl")
    with DeskScene() as scene:
        types = {o: t for o, t in service.problem.objects.items() if t in ("item", "marker")}
        samplers.sample_init(scene, service.problem.init, types, np.random.default_rng(seed), "test")
        executive = Executive(
            scene,
            service,
            SKILLS,
            OracleExecutor(),
            grounding="truth",
            replan=replan,
            perturb=perturb,
            seed=seed,
            on_record=on_record,
        )  # type: ignore[arg-type]
        return executive.run()


def _shut_goal(folder: Path) -> Path:
    """A one-skill goal: shut the right drawer, open at the start."""
    goal = folder / "shut.pddl"
    goal.write_text("""(define (problem shut) (:domain ember) (:objects robot - robot)
  (:init (opened right-drawer)) (:goal (not (opened right-drawer))))""")
    return goal


# Seeds whose oracle runs succeed (docs/execution.md reports the rate over seeds).
@pytest.mark.parametrize("task,seed", [("organize-desk", 0), ("organize-markers", 12), ("rearrange", 1)])
def test_oracle_reaches_the_paper_goals(task: str, seed: int) -> None:
    result = run_goal(task, seed)
    assert result.success and result.believed_success, result.to_json()
    assert result.steps <= result.budget
    assert f"believed the goal reached after {result.steps} steps" in result.events


def test_a_drop_is_recovered_by_replanning() -> None:
    result = run_goal("organize-desk", 0, perturb="drop")
    assert result.success, result.to_json()
    assert result.replans >= 1 and result.skills_executed > 8


def test_without_replanning_a_drop_is_not_recovered() -> None:
    result = run_goal("organize-desk", 0, perturb="drop", replan=False)
    assert not result.success
    assert result.replans == 0 and result.skills_executed == 8


def test_the_trace_replays_to_the_same_ground_truth(tmp_path: Path) -> None:
    records: list[dict[str, object]] = []
    header = {
        "kind": "header",
        "goal": "goals/organize-desk.pddl",
        "domain": "domain/ember.pddl",
        "seed": 0,
        "objects": "test",
        "cameras": ["wrist", "left-shoulder", "right-shoulder", "left-waist"],
    }
    result = run_goal("organize-desk", 0, perturb="drop", on_record=records.append)
    assert result.success
    path = tmp_path / "trace.jsonl"
    path.write_text("\n".join(json.dumps(r) for r in [header, *records]) + "\n")
    same = replay(path)
    assert len(same) == sum(1 for r in records if r["kind"] == "step")
    assert all(ok for _, ok in same)


def test_executor_classes_need_a_name() -> None:
    with pytest.raises(TypeError, match="must set a class attribute `name`"):

        class Nameless(Executor):
            def begin(self, step: Step, spec: object, scene: object) -> None: ...

            def act(self, obs: np.ndarray) -> np.ndarray | None:
                return None


def _untrained(path: Path, cfg: LearnerConfig) -> Path:
    """Untrained weights with a head for every stage of every skill."""
    model = EmberModel(cfg)
    for spec in SKILLS.values():
        for stage in skill_stages(spec, cfg):
            model.add_stage(stage)
    checkpoint.save(model, path, SPEC.sha256)
    return path


@pytest.fixture(scope="module")
def tiny_weights(tmp_path_factory: pytest.TempPathFactory) -> Path:
    cfg = LearnerConfig(z_dim=8, channels=(8, 16, 16, 16), hidden=32, head_layers=3)
    return _untrained(tmp_path_factory.mktemp("w") / "tiny.safetensors", cfg)


@pytest.fixture(scope="module")
def tiny_pixel_weights(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """ember-no-vae's weights: CNN heads on the pixels."""
    cfg = LearnerConfig(method="ember-no-vae", z_dim=8, channels=(4, 8, 8, 8), hidden=16, head_layers=3)
    return _untrained(tmp_path_factory.mktemp("w") / "tiny-no-vae.safetensors", cfg)


@pytest.mark.parametrize("name", list(EXECUTORS))
def test_every_registered_executor_conforms(name: str, tiny_weights: Path, tiny_pixel_weights: Path) -> None:
    """Every executor runs a skill through the 5-D action and reports through the same interface."""
    cls = executor_class(name)
    weights = tiny_pixel_weights if name == "ember-no-vae" else tiny_weights
    executor = cls(weights, SPEC.sha256, method=name) if issubclass(cls, LearnedExecutor) else cls()
    assert isinstance(executor, Executor)
    with DeskScene() as scene:
        for row in ("open-cabinet", "grasp-from-desk/single"):
            start = samplers.sample_skill(scene, row, np.random.default_rng(0), "test")
            assert start.action is not None
            step = Step(start.action, ("robot", *start.targets))
            executor.begin(step, SKILLS[start.action], scene if executor.privileged else None)
            for _ in range(8):
                a = executor.act(scene.render())
                if a is None:
                    break
                a = np.asarray(a, float)
                assert a.shape == (5,) and np.all(np.isfinite(a))
                scene.step(a)
            assert isinstance(executor.believes_done(), bool)


runner = CliRunner()


def test_run_json_with_the_oracle(tmp_path: Path) -> None:
    trace = tmp_path / "t.jsonl"
    video = tmp_path / "v.gif"
    r = runner.invoke(
        app,
        [
            "run",
            "--goal",
            "goals/organize-desk.pddl",
            "--executor",
            "oracle",
            "--seed",
            "0",
            "--trace",
            str(trace),
            "--video",
            str(video),
            "--json",
        ],
    )
    assert r.exit_code == 0, r.stderr
    payload = json.loads(r.stdout)
    assert {"success", "believed_success", "skills_executed", "replans", "steps", "seconds"} <= set(payload)
    assert payload["success"] is True
    lines = [json.loads(x) for x in trace.read_text().splitlines()]
    assert lines[0]["kind"] == "header" and any(x["kind"] == "step" for x in lines)
    assert Path(payload["video"]).exists()


def test_run_without_weights_says_how_to_train(tmp_path: Path) -> None:
    r = runner.invoke(app, ["run", "--goal", "goals/rearrange.pddl", "--weights", str(tmp_path / "none.safetensors")])
    assert r.exit_code == 2
    assert "ember-tamp train" in " ".join(r.stderr.split())


def test_run_bad_input() -> None:
    r = runner.invoke(app, ["run", "--goal", "goals/rearrange.pddl", "--executor", "orcale"])
    assert r.exit_code == 2 and "did you mean 'oracle'" in r.stderr
    r = runner.invoke(app, ["run", "--goal", "goals/rearrange.pddl", "--executor", "oracle", "--perturb", "dorp"])
    assert r.exit_code == 2 and "did you mean 'drop'" in r.stderr


def test_run_with_learned_skills_and_classifier_grounding(tiny_weights: Path, tmp_path: Path) -> None:
    """The default path: learned executor, classifier grounding, one set of weights loaded once."""
    goal = _shut_goal(tmp_path)
    r = runner.invoke(app, ["run", "--goal", str(goal), "--weights", str(tiny_weights), "--seed", "0", "--json"])
    assert r.exit_code == 0, r.stdout + r.stderr
    payload = json.loads(r.stdout)
    # Untrained heads: whatever they decide, the loop runs within its budget and reports it.
    assert payload["steps"] <= payload["budget"] and isinstance(payload["success"], bool)
    # Without --json the last line says what read the belief: the grounding heads, the default.
    r = runner.invoke(app, ["run", "--goal", str(goal), "--weights", str(tiny_weights), "--seed", "0"])
    assert r.exit_code == 0 and "as read by the grounding heads;" in " ".join(r.stdout.split()), r.stdout + r.stderr


def test_a_method_is_refused_on_weights_without_its_networks(tiny_weights: Path) -> None:
    r = runner.invoke(
        app, ["eval", "skills", "--methods", "ember-no-vae", "--rows", "open-cabinet", "--weights", str(tiny_weights)]
    )
    assert r.exit_code == 2 and "needs weights trained with" in " ".join(r.stderr.split())


def test_eval_skills_and_tasks_with_learned_methods(tiny_weights: Path, tmp_path: Path) -> None:
    """Tables 1 and 2 run the learned methods from the weights and merge into a results file."""
    out = tmp_path / "skills.json"
    r = runner.invoke(
        app,
        ["eval", "skills", "--methods", "ember,bee,ember-skill-reward", "--rows", "close-right-drawer",
         "--trials", "1", "--weights", str(tiny_weights), "--out", str(out), "--json"],
    )  # fmt: skip
    assert r.exit_code == 0, r.stdout + r.stderr
    doc = json.loads(out.read_text())
    assert set(doc) == {"ember", "bee", "ember-skill-reward"}
    assert doc["ember"]["close-right-drawer"]["trials"] == 1
    goal = _shut_goal(tmp_path)
    r = runner.invoke(
        app,
        ["eval", "tasks", "--methods", "ember-no-replan,oracle-grounded", "--goals", str(goal), "--trials", "1",
         "--weights", str(tiny_weights), "--json"],
    )  # fmt: skip
    assert r.exit_code == 0, r.stdout + r.stderr
    for method in ("ember-no-replan", "oracle-grounded"):  # the oracle's skills need no networks of their own
        row = json.loads(r.stdout)[method]["shut"]
        assert row["trials"] == 1 and row["successes"] in (0, 1) and len(row["steps"]) == 1
    r = runner.invoke(app, ["eval", "tasks", "--methods", "ember-no-replans", "--goals", str(goal)])
    assert r.exit_code == 2 and "did you mean 'ember-no-replan'" in r.stderr


def test_oracle_grounded_runs_the_oracles_skills_under_the_learned_grounding(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Table 2's ``oracle-grounded``: the oracle acts, the run's grounder reads; ``oracle`` reads the truth."""
    from types import SimpleNamespace

    from ember_tamp.execution import executive as executive_module
    from ember_tamp.execution.executors import OracleExecutor
    from ember_tamp.execution.tasks import evaluate_tasks
    from ember_tamp.skillspec import load_skills

    goal = _shut_goal(tmp_path)
    made: list[dict[str, object]] = []

    class Recorder:
        def __init__(self, scene: object, service: object, skills: object, executor: object, **kw: object) -> None:
            made.append({"executor": executor, **kw})

        def run(self) -> SimpleNamespace:
            return SimpleNamespace(success=True, believed_success=True, steps=1, events=[])

    monkeypatch.setattr(executive_module, "Executive", Recorder)
    grounder = SimpleNamespace(cameras=("wrist", "left-shoulder", "right-shoulder", "left-waist"))
    for method in ("oracle-grounded", "oracle"):
        evaluate_tasks(Path("domain/ember.pddl"), [goal], method, 1, "test", 0, load_skills(), grounder=grounder)
    grounded, truth = made
    assert isinstance(grounded["executor"], OracleExecutor) and isinstance(truth["executor"], OracleExecutor)
    assert (grounded["grounding"], grounded["grounder"]) == ("classifiers", grounder)
    assert (truth["grounding"], truth["grounder"]) == ("truth", None)


def test_table_2_starts_on_validation_objects_are_drawn_apart_from_the_test_ones() -> None:
    """Test starts keep the seeds their figures were measured with; validation ones differ from them."""
    import zlib

    from ember_tamp.execution.tasks import draw_start, start_seed

    name = "organize-markers"
    assert start_seed(name, 0, 3, "test") == [0, zlib.crc32(name.encode()), 3]
    service = PlanningService(DOMAIN, ROOT / "goals" / f"{name}.pddl")

    def markers(split: str, trial: int) -> np.ndarray:
        with DeskScene() as scene:
            draw_start(scene, service, name, 0, trial, split)
            return np.array([scene.pose(it.body)[0] for _, it in sorted(scene.items.items()) if it.kind == "marker"])

    # Markers differ between splits in their looks alone: unsalted, trial i was one start on both.
    for trial in range(3):
        assert np.abs(markers("val", trial) - markers("test", trial)).max() > 0.01
    assert np.array_equal(markers("val", 1), markers("val", 1))  # seeded: the same start again


def test_a_stopped_evaluation_resumes_from_its_trial_log(
    tiny_weights: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """``--log``: trials recorded for the same context are read back, never rerun; others run and append."""
    from ember_tamp.skillspec import find_skill
    from ember_tamp.triallog import file_sha256, skill_settings

    log = tmp_path / "trials.jsonl"
    context = {"table": "skills", "method": "oracle", "objects": "test", "seed": 0, "mpc": None, "weights": None}
    settings = skill_settings([find_skill("close-right-drawer")])
    # Trial 0 as a stopped run left it: a failure, which the oracle would not repeat (it closes the drawer).
    row = {"row": "close-right-drawer", "settings": settings}
    log.write_text(
        json.dumps({"context": context, **row, "trial": 0, "result": {"success": False}})
        + "\n"
        + json.dumps({"context": {**context, "seed": 1}, **row, "trial": 1, "result": {}})
        + '\n{"context": {"table": "ski'  # a line cut off mid-write
    )
    args = ["eval", "skills", "--methods", "oracle", "--rows", "close-right-drawer", "--log", str(log), "--json"]
    r = runner.invoke(app, [*args, "--trials", "2"])
    assert r.exit_code == 0, r.stdout + r.stderr
    assert json.loads(r.stdout)["oracle"]["close-right-drawer"] == {"successes": 1, "trials": 2}
    assert "unreadable trial record" in r.stderr and f"{log}:3" in " ".join(r.stderr.split())
    records = [json.loads(line) for line in log.read_text().splitlines()[3:]]
    assert [(x["trial"], x["result"]) for x in records] == [(1, {"success": True})], "only trial 1 ran"
    r = runner.invoke(app, [*args, "--trials", "2"])
    assert json.loads(r.stdout)["oracle"]["close-right-drawer"]["successes"] == 1
    assert len(log.read_text().splitlines()) == 4, "a finished evaluation reruns nothing"
    # A skill's YAML edited in place between two runs on one log: the second runs its trials again.
    folder = tmp_path / "skills"
    folder.mkdir()
    yaml_file = folder / "close-right-drawer.yaml"
    yaml_file.write_text(find_skill("close-right-drawer").path.read_text())  # type: ignore[union-attr]
    edited = [*args, "--trials", "1", "--skills", str(folder)]
    assert runner.invoke(app, edited).exit_code == 0
    lines = len(log.read_text().splitlines())
    assert runner.invoke(app, edited).exit_code == 0 and len(log.read_text().splitlines()) == lines
    yaml_file.write_text(yaml_file.read_text() + "  stop_in_order: true\n")
    r = runner.invoke(app, edited)
    assert r.exit_code == 0, r.stdout + r.stderr
    assert len(log.read_text().splitlines()) == lines + 1, "the edited skill's trial ran again"

    goal = _shut_goal(tmp_path)
    tasks = ["eval", "tasks", "--methods", "ember-no-replan", "--goals", str(goal), "--weights", str(tiny_weights)]
    r = runner.invoke(app, [*tasks, "--trials", "1", "--log", str(tmp_path / "tasks.jsonl"), "--json"])
    assert r.exit_code == 0, r.stdout + r.stderr
    first = json.loads(r.stdout)["ember-no-replan"]["shut"]
    (record,) = [json.loads(line) for line in (tmp_path / "tasks.jsonl").read_text().splitlines()]
    assert record["context"]["weights"] == file_sha256(tiny_weights) and record["row"].startswith("shut@")
    assert isinstance(record["result"]["events"], list), "why the trial ended, for the record"
    r = runner.invoke(app, [*tasks, "--trials", "1", "--log", str(tmp_path / "tasks.jsonl"), "--json"])
    assert json.loads(r.stdout)["ember-no-replan"]["shut"] == first
    assert len((tmp_path / "tasks.jsonl").read_text().splitlines()) == 1
    # Grounded elsewhere: a trial of its own, run by an executive that grounds there, its context recorded.
    import ember_tamp.execution.executive as executive_module

    made: list[str] = []

    class Spied(Executive):
        def __init__(self, *args: Any, **kwargs: Any) -> None:
            super().__init__(*args, **kwargs)
            made.append(self.ground_at)

    monkeypatch.setattr(executive_module, "Executive", Spied)
    split = [*tasks, "--trials", "1", "--log", str(tmp_path / "tasks.jsonl"), "--ground-at", "split", "--json"]
    r = runner.invoke(app, split)
    assert r.exit_code == 0, r.stdout + r.stderr
    assert made == ["split"]
    records = [json.loads(line) for line in (tmp_path / "tasks.jsonl").read_text().splitlines()]
    assert len(records) == 2 and records[1]["context"]["ground_at"] == "split"
    assert records[0]["context"]["ground_at"] == DEFAULT_GROUND_AT
    home = [*split[:-2], "home", "--json"]
    assert runner.invoke(app, home).exit_code == 0 and made == ["split", "home"]
    records = [json.loads(line) for line in (tmp_path / "tasks.jsonl").read_text().splitlines()]
    assert len(records) == 3 and "ground_at" not in records[2]["context"], "as logs before the option were"
    # On validation objects a trial's context says its start is drawn apart from the test ones
    # (tasks.start_seed), so a log of the starts before is not read back for them.
    val = [*tasks, "--trials", "1", "--objects", "val", "--log", str(tmp_path / "tasks.jsonl"), "--json"]
    assert runner.invoke(app, val).exit_code == 0
    records = [json.loads(line) for line in (tmp_path / "tasks.jsonl").read_text().splitlines()]
    assert records[-1]["context"]["starts"] == "apart" and "starts" not in records[0]["context"]
    r = runner.invoke(app, [*tasks, "--ground-at", "hom"])
    assert r.exit_code == 2 and "did you mean 'home'" in r.stderr and "Traceback" not in r.stderr


class Quitter(Executor):
    """An executor that gives up before acting, every time (a detector and a grounding that disagree do the same)."""

    name = "quitter"

    def begin(self, step: Step, spec: object, scene: object) -> None:
        pass

    def act(self, obs: np.ndarray) -> np.ndarray | None:
        return None


def test_skills_that_end_before_acting_still_spend_the_tasks_budget(tmp_path: Path) -> None:
    """Every attempt costs at least one step, so replanning a skill that never acts ends within the budget;
    attempts that change nothing, world or belief, end the run as stuck well before it."""
    goal = tmp_path / "open-cabinet.pddl"
    goal.write_text(problem("open-cabinet", "", "", "(opened cabinet)"))
    service = PlanningService(DOMAIN, goal)
    calls = 0
    plan = service.plan

    def counted(state: frozenset[str] | None = None) -> object:
        nonlocal calls
        calls += 1
        assert calls <= 1 + 100, "the executive replans without end"
        return plan(state)

    service.plan = counted  # type: ignore[method-assign, assignment]
    with DeskScene() as scene:
        samplers.sample_init(scene, service.problem.init, {}, np.random.default_rng(0), "test")
        forgotten = []
        forget = scene.forget
        scene.forget = lambda snap: (forgotten.append(snap), forget(snap))[-1]  # type: ignore[method-assign]
        result = Executive(scene, service, SKILLS, Quitter(), grounding="truth").run()  # type: ignore[arg-type]
    assert not result.success and result.steps == 0
    assert result.skills_executed == IDLE_ATTEMPTS and calls == IDLE_ATTEMPTS, "the first plan, two replans"
    assert any(e.startswith("stuck: (open-cabinet robot) ended without acting 3 times") for e in result.events)
    assert len(forgotten) == result.skills_executed, "every skill's saved physics state is freed"
    # With the rule out of the way, the charge per attempt alone ends the run at its budget.
    import ember_tamp.execution.executive as executive_module

    calls = 0
    with DeskScene() as scene, pytest.MonkeyPatch.context() as patch:
        patch.setattr(executive_module, "IDLE_ATTEMPTS", 10**6)
        samplers.sample_init(scene, service.problem.init, {}, np.random.default_rng(0), "test")
        result = Executive(scene, service, SKILLS, Quitter(), grounding="truth").run()  # type: ignore[arg-type]
    assert result.skills_executed == result.budget == 100 and calls == 1 + result.budget


class Listener(Quitter):
    """A quitter that records what the executive tells it before each skill."""

    name = "listener"

    def __init__(self) -> None:
        self.events: list[tuple[str, float | None]] = []

    def robot_gripper(self, command: float) -> None:
        self.events.append(("told", command))

    def begin(self, step: Step, spec: object, scene: object) -> None:
        self.events.append(("begin", None))


def test_the_executive_tells_each_skill_the_robots_gripper_command(tiny_weights: Path, tmp_path: Path) -> None:
    """Before every skill the executor hears the robot's last gripper command; a learned one starts from it."""
    goal = tmp_path / "open-cabinet.pddl"
    goal.write_text(problem("open-cabinet", "", "", "(opened cabinet)"))
    listener = Listener()
    with DeskScene() as scene:
        samplers.sample_init(scene, PlanningService(DOMAIN, goal).problem.init, {}, np.random.default_rng(0), "test")
        scene.gripper = 1.0  # shut, as after a grasp
        Executive(scene, PlanningService(DOMAIN, goal), SKILLS, listener, grounding="truth").run()
    assert listener.events[:2] == [("told", 1.0), ("begin", None)]
    assert [kind for kind, _ in listener.events] == ["told", "begin"] * (len(listener.events) // 2)
    learned = LearnedExecutor(tiny_weights, SPEC.sha256)
    step = Step("place-in-left-drawer", ("robot", "o1"))
    learned.robot_gripper(1.0)
    learned.begin(step, SKILLS["place-in-left-drawer"], None)
    assert learned._policy.grip == 1.0, "the policy continues from the robot's command"
    learned.begin(step, SKILLS["place-in-left-drawer"], None)
    assert learned._policy.grip is None, "told afresh before each skill, never a stale command"
    cabinet = SKILLS["place-in-cabinet"].model_copy(update={"mpc": {"L": 2}})  # a horizon of its own
    learned.begin(Step("place-in-cabinet", ("robot", "o1")), cabinet, None)
    assert learned._policy.cfg.mpc.L == 2, "a skill's YAML over the weights' search"
    searched = LearnedExecutor(tiny_weights, SPEC.sha256, mpc={"L": 3, "m0": 7})  # run/eval tasks --mpc
    searched.begin(Step("place-in-cabinet", ("robot", "o1")), cabinet, None)
    assert (searched._policy.cfg.mpc.L, searched._policy.cfg.mpc.m0) == (3, 7), "the command line's over both"


def test_a_skill_that_stops_by_the_grounding_is_done_when_it_reads_the_steps_effects(tiny_weights: Path) -> None:
    """mpc.stop_by: grounding: the executive tells the skill how its grounding reads the step's effects."""
    from ember_tamp.evaluation import run_learned
    from ember_tamp.grounding.grounder import Reading
    from ember_tamp.grounding.registry import load_registry

    class Shut:  # a grounding that reads the right drawer shut, whatever it sees
        bindings = load_registry()

        def ground(self, obs: np.ndarray) -> list[Reading]:
            return [Reading("(opened right-drawer)", 0.1, False)]

    step = Step("close-right-drawer", ("robot",))
    service = PlanningService(DOMAIN, ROOT / "goals" / "organize-desk.pddl")
    with DeskScene() as scene:
        reader = Executive(scene, service, SKILLS, OracleExecutor(), grounder=Shut())._effects_reader(step)  # type: ignore[arg-type]
        assert reader is not None and reader(scene.render()) == pytest.approx(0.9), "(not (opened right-drawer))"
        assert Executive(scene, service, SKILLS, OracleExecutor(), grounding="truth")._effects_reader(step) is None
        obs = scene.render()
    spec = SKILLS["close-right-drawer"]
    learned = LearnedExecutor(tiny_weights, SPEC.sha256, mpc={"stop_by": "grounding", "stop_frames": 1})
    learned.effects_reader(lambda obs: 0.9)
    learned.begin(step, spec, None)
    learned.act(obs)
    assert learned.believes_done(), "done on the grounding's reading, not the untrained classifier"
    learned.begin(step, spec, None)
    assert learned._policy.done is None, "told afresh before each skill; without it, its classifier"
    model, _ = checkpoint.load(tiny_weights, SPEC.sha256)
    with DeskScene(cameras=tuple(model.cfg.cameras)) as scene:
        samplers.sample_skill(scene, "close-right-drawer", np.random.default_rng(0), "test")
        with pytest.raises(BadInput, match="stops by the grounding"):
            run_learned(scene, model, spec, "ember", 3, [0], {"stop_by": "grounding"})
        by_grounding = {"stop_by": "grounding", "stop_frames": 1}
        assert run_learned(scene, model, spec, "ember", 3, [0], by_grounding, done=lambda o: 0.9) == 0
        never = run_learned(scene, model, spec, "ember", 2, [0], {"stop_by": "grounding"}, stop_when_believed=False)
        assert never is None or 0 <= never <= 2, "recorded whole (never stopped), it needs no reader"


def test_eval_skills_hands_a_grounding_stopped_skill_its_grounders_reading(tiny_weights: Path) -> None:
    """evaluate_skills reads a grounding-stopped skill's effects through the grounder it is given."""
    from ember_tamp.evaluation import evaluate_skills
    from ember_tamp.grounding.grounder import Reading
    from ember_tamp.grounding.registry import load_registry

    class Shut:  # reads the right drawer shut: the skill stops on the first frame
        bindings = load_registry()
        calls = 0

        def ground(self, obs: np.ndarray) -> list[Reading]:
            Shut.calls += 1
            return [Reading("(opened right-drawer)", 0.1, False)]

    model, _ = checkpoint.load(tiny_weights, SPEC.sha256)
    spec = SKILLS["close-right-drawer"].model_copy(update={"mpc": {"stop_by": "grounding", "stop_frames": 1}})
    skills = {**SKILLS, "close-right-drawer": spec}
    rows = ["close-right-drawer"]
    result = evaluate_skills(SPEC, rows, 1, "test", 0, "ember", model=model, skills=skills, grounder=Shut())
    assert Shut.calls == 1 and result["close-right-drawer"] == {"successes": 0, "trials": 1}, "stopped, still open"
    with pytest.raises(BadInput, match="stops by the grounding"):
        evaluate_skills(SPEC, rows, 1, "test", 0, "ember", model=model, skills=skills)


def test_run_learned_shows_on_step_every_frame_it_observes(tiny_weights: Path) -> None:
    """Frames 0..max_steps, each with the policy that has just read it (stop_rules.py records them)."""
    from ember_tamp.evaluation import run_learned

    model, _ = checkpoint.load(tiny_weights, SPEC.sha256)
    seen: list[tuple[int, int]] = []
    with DeskScene(cameras=tuple(model.cfg.cameras)) as scene:
        samplers.sample_skill(scene, "close-right-drawer", np.random.default_rng(0), "test")
        first = run_learned(scene, model, SKILLS["close-right-drawer"], "ember", 3, [0], {"fast": True},
                            stop_when_believed=False,
                            on_step=lambda t, policy: seen.append((t, len(policy.probs))))  # fmt: skip
    assert seen == [(0, 1), (1, 1), (2, 1), (3, 1)] and (first is None or 0 <= first <= 3)


def test_a_trials_outcome_does_not_depend_on_what_ran_before_it(monkeypatch: pytest.MonkeyPatch) -> None:
    """Each evaluation trial runs in a world of its own: a row run after others ends as it does alone."""
    import ember_tamp.evaluation as evaluation

    ends: dict[str, list[tuple[float, ...]]] = {}
    judge = evaluation.judge_skill

    def recording(domain, action, targets, scene):  # type: ignore[no-untyped-def]
        poses = (scene.pose(it.body)[0] for it in scene.items.values())
        ends.setdefault(action, []).append(tuple(float(x) for pose in poses for x in pose))
        return judge(domain, action, targets, scene)

    monkeypatch.setattr(evaluation, "judge_skill", recording)
    row = "place-in-right-drawer"
    # random samples the row's kept gripper (its YAML's gripper_keep), which showed the carry-over
    evaluation.evaluate_skills(SPEC, [row], 1, "test", 23, executor="random", skills=SKILLS)
    alone = ends.pop(row)
    evaluation.evaluate_skills(SPEC, ["open-left-drawer", row], 1, "test", 23, executor="random", skills=SKILLS)
    assert ends[row] == alone, "the same seed ends in the same state, bit for bit, whatever ran before"


@pytest.mark.parametrize("ground_at", GROUND_AT)
def test_the_state_after_a_skill_is_grounded_where_ground_at_says(ground_at: str, tmp_path: Path) -> None:
    """home: after the arm's return (the paper's order); end: on the skill's last frame, before it."""
    goal = tmp_path / "open-cabinet.pddl"
    goal.write_text(problem("open-cabinet", "", "", "(opened cabinet)"))
    steps: list[tuple[int, str]] = []
    grounded: list[int] = []

    class Watched(Executive):
        def ground(self, predicted: frozenset[str], *args: Any) -> tuple[frozenset[str], list[str]]:
            grounded.append(self.t)
            return super().ground(predicted, *args)

    service = PlanningService(DOMAIN, goal)
    with DeskScene() as scene:
        samplers.sample_init(scene, service.problem.init, {}, np.random.default_rng(0), "test")
        executive = Watched(
            scene,
            service,
            SKILLS,
            OracleExecutor(),
            grounding="truth",
            on_record=lambda r: steps.append((r["t"], r["skill"])) if r["kind"] == "step" else None,
            ground_at=ground_at,
        )
        assert executive.run().success
    skill_end = max(t for t, s in steps if s != "arm-reset")
    home = max(t for t, s in steps if s == "arm-reset")
    assert skill_end < home
    # the start, after the one skill, and the final reading (at home, whatever ground_at says)
    assert grounded == [0, skill_end if ground_at == "end" else home, home]  # both, split: truth reads home alone
    r = runner.invoke(app, ["run", "--goal", str(goal), "--ground-at", "ned"])
    assert r.exit_code == 2 and "did you mean 'end'" in r.stderr and "Traceback" not in r.stderr


@pytest.mark.parametrize(
    ("ground_at", "read"),
    [
        ("both", {"(at ? cabinet)": 0.3, "(at ? desk)": 0.8}),  # each atom's larger p
        ("split", {"(at ? cabinet)": 0.2, "(at ? desk)": 0.1}),  # the cabinet from the end, the desk from home
    ],
)
def test_the_skills_last_frame_and_the_frame_at_home_are_read_as_ground_at_says(
    ground_at: str, read: dict[str, float]
) -> None:
    """both: each atom's likelier reading of the two frames; split: a ``home: false`` atom's from the end."""
    from ember_tamp.grounding.grounder import Reading
    from ember_tamp.grounding.registry import Binding

    class TwoFrames:  # frame 0 is the one at home, frame 1 the skill's last
        bindings = (Binding("(at ? cabinet)", home=False), Binding("(at ? desk)"))

        def read(self, obs: np.ndarray) -> list[list[Reading]]:
            home = [Reading("(at ? cabinet)", 0.3, False), Reading("(at ? desk)", 0.1, False)]
            end = [Reading("(at ? cabinet)", 0.2, False), Reading("(at ? desk)", 0.8, True)]
            return [home, end][: len(obs)]

    at_home = {"(at ? cabinet)": 0.3, "(at ? desk)": 0.1}
    service = PlanningService(DOMAIN, ROOT / "goals" / "organize-desk.pddl")
    with DeskScene() as scene:
        executive = Executive(scene, service, SKILLS, OracleExecutor(), grounder=TwoFrames(), ground_at=ground_at)  # type: ignore[arg-type]
        executive.ground(frozenset())
        assert executive.readings == at_home  # no skill's end: home alone
        executive.ground(frozenset(), frozenset(), scene.render())
        assert executive.readings == read
        executive.ground(frozenset())
        assert executive.readings == at_home  # the end frame is not kept


def test_an_atom_unseen_from_home_keeps_its_belief_unless_the_skill_that_changed_it_saw_it_go() -> None:
    """``home: false``: "does not hold" counts only on the last frame of the skill that was to change it."""
    from ember_tamp.grounding.grounder import Reading
    from ember_tamp.grounding.registry import Binding

    class CabinetLooksEmpty:
        bindings = (Binding("(at ? cabinet)", home=False), Binding("(at ? desk)"))

        def read(self, obs: np.ndarray) -> list[list[Reading]]:
            frame = [Reading("(at ? cabinet)", 0.1, False), Reading("(at ? desk)", 0.9, True)]
            return [frame for _ in obs]

    belief = frozenset({"(at object1 cabinet)", "(at object2 desk)", "(opened cabinet)"})
    service = PlanningService(DOMAIN, ROOT / "goals" / "organize-desk.pddl")
    with DeskScene() as scene:
        for ground_at in GROUND_AT:
            executive = Executive(
                scene, service, SKILLS, OracleExecutor(), grounder=CabinetLooksEmpty(), ground_at=ground_at
            )  # type: ignore[arg-type]
            assert executive.ground(belief)[0] == belief, "after no skill, or one that did not touch it"
            acted = frozenset({"(at object1 cabinet)", "(in object1 robot)", "(grasped robot)"})
            moved = executive.ground(belief, acted, scene.render() if ground_at in ("both", "split") else None)[0]
            if ground_at == "home":  # the skill's end was not looked at
                assert moved == belief
            else:  # the place's own last frame shows the cabinet empty: the item is elsewhere
                assert "(at object1 cabinet)" not in moved and "(at object1 desk)" in moved


class SeesNothing:
    """A grounding that reads every atom unknown: the belief is what the plan predicted."""

    def __init__(self) -> None:
        from ember_tamp.grounding.registry import Binding

        self.bindings = (Binding("(opened cabinet)"),)

    def read(self, obs: np.ndarray) -> list[list[Any]]:
        from ember_tamp.grounding.grounder import Reading

        return [[Reading("(opened cabinet)", 0.5, None)] for _ in obs]


def _open_cabinet_goal(tmp_path: Path) -> PlanningService:
    goal = tmp_path / "open-cabinet.pddl"
    goal.write_text(problem("open-cabinet", "", "", "(opened cabinet)"))
    return PlanningService(DOMAIN, goal)


def test_an_executor_without_success_detection_under_a_learned_grounding_ends_its_skills_not_fails_them(
    tmp_path: Path,
) -> None:
    """The oracle under a learned grounding cannot see its own success: a skill it finishes is said to end."""
    from ember_tamp.execution.executive import SCRIPT_DONE

    service = _open_cabinet_goal(tmp_path)
    said: dict[str, list[str]] = {"classifiers": [], "truth": []}
    for grounding, grounder in (("classifiers", SeesNothing()), ("truth", None)):
        with DeskScene() as scene:
            samplers.sample_init(scene, service.problem.init, {}, np.random.default_rng(0), "test")
            run = Executive(
                scene,
                service,
                SKILLS,
                OracleExecutor(),
                grounding=grounding,
                grounder=grounder,
                on_event=said[grounding].append,
            )  # type: ignore[arg-type]
            result = run.run()
        assert result.success
        (skill,) = result.skills
        if grounding == "classifiers":
            assert not skill.success and skill.ended and skill.why == SCRIPT_DONE
            assert any(line.startswith("(open-cabinet robot): ended in") for line in said[grounding])
        else:  # the truth sees the door open: the skill succeeds
            assert skill.success and not skill.ended and any("succeeded in" in line for line in said[grounding])
    assert not any(": failed in" in line for lines in said.values() for line in lines)

    class Detector(Quitter):  # a plug-in with a success detector of its own need not say so
        name = "detector"

        def believes_done(self) -> bool:
            return False

    assert Detector.detects_success and LearnedExecutor.detects_success
    assert not Quitter.detects_success and not OracleExecutor.detects_success


@pytest.mark.parametrize("replan", [True, False])
def test_the_final_grounding_revises_the_belief_the_run_ended_with(replan: bool, tmp_path: Path) -> None:
    """believed_success: the last reading starts from the run's final belief, not the start's."""
    service = _open_cabinet_goal(tmp_path)
    with DeskScene() as scene:
        samplers.sample_init(scene, service.problem.init, {}, np.random.default_rng(0), "test")
        executive = Executive(scene, service, SKILLS, OracleExecutor(), grounder=SeesNothing(), replan=replan)  # type: ignore[arg-type]
        result = executive.run()
    assert result.success and result.believed_success, "the door the plan opened is still believed open"


def test_a_skill_with_release_steps_is_over_that_many_steps_after_it_let_go(tiny_weights: Path) -> None:
    """mpc.release_steps: `run_learned` stops there and the learned executor returns no action from then on."""
    import torch

    from ember_tamp.evaluation import run_learned
    from ember_tamp.learning import policy as policy_module

    calls: list[int] = []

    def shut_three_times(*args: object, **kwargs: object) -> torch.Tensor:
        """A search that holds for three steps and then lets go (the latch is the search's own, not tested here)."""
        calls.append(1)
        return torch.tensor([0.0, 0.0, 0.0, 0.0, 1.0 if len(calls) <= 3 else 0.0])

    released = {"gripper_latch": True, "release_steps": 1}
    spec = SKILLS["place-in-left-drawer"]
    model, _ = checkpoint.load(tiny_weights, SPEC.sha256)
    seen: list[tuple[int, int]] = []
    with pytest.MonkeyPatch.context() as mp, DeskScene(cameras=tuple(model.cfg.cameras)) as scene:
        mp.setattr(policy_module, "select_action", shut_three_times)
        samplers.sample_skill(scene, "place-in-left-drawer", np.random.default_rng(0), "test")
        scene.gripper = 1.0  # holding, as the skill begins
        obs = scene.render()
        record = lambda t, policy: seen.append((t, policy.open_steps))  # noqa: E731
        run_learned(scene, model, spec, "ember", 60, [0], released, stop_when_believed=False, on_step=record)
        assert seen[-1] == (5, 2), "three steps held, the step that let go and one more, then over"
        calls.clear()
        learned = LearnedExecutor(tiny_weights, SPEC.sha256, mpc=released)
        learned.robot_gripper(1.0)
        learned.begin(Step("place-in-left-drawer", ("robot", "o1")), spec, None)
        actions = []
        while (a := learned.act(obs)) is not None and len(actions) < 60:
            actions.append(a)
    assert a is None and [float(x[4]) for x in actions] == [1.0, 1.0, 1.0, 0.0, 0.0], "over after its two open steps"
    unlatched = {"release_steps": 0}
    calls.clear()
    with pytest.MonkeyPatch.context() as mp, DeskScene(cameras=tuple(model.cfg.cameras)) as scene:
        mp.setattr(policy_module, "select_action", shut_three_times)
        samplers.sample_skill(scene, "place-in-left-drawer", np.random.default_rng(0), "test")
        seen.clear()
        run_learned(scene, model, spec, "ember", 8, [0], unlatched, stop_when_believed=False, on_step=record)
    assert seen[-1][0] == 8, "without it the skill runs its steps"
