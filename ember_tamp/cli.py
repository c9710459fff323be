"""The ``ember-tamp`` command.

Exit codes (also in the README): 0 success, 1 internal error, 2 bad input, 3 goal unsolvable,
4 planner time-out. Bad input never prints a traceback; an internal error prints one only with
``EMBER_TAMP_DEBUG=1``.

Commands import what they need when they run, so ``ember-tamp plan`` never loads torch or
PyBullet and answers in well under the 2.5 s it is allowed.
"""

from __future__ import annotations

import functools
import json
import os
import sys
import traceback
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any, TypeVar

import typer
from rich.console import Console

from ember_tamp import paths
from ember_tamp.errors import BadInput, EmberError, ExitCode, Problem, Unsolvable, nearest_file

if TYPE_CHECKING:  # the learner imports torch: only where a command needs it
    from ember_tamp.learning.config import LearnerConfig
    from ember_tamp.learning.offline import DatasetTrainer
    from ember_tamp.skillspec import SkillSpec

app = typer.Typer(
    name="ember-tamp",
    help="EMBER: example-driven model-based RL skills, sequenced by a STRIPS planner.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)
bench_app = typer.Typer(help="Benchmarks: each measures a naive baseline in the same run.", no_args_is_help=True)
app.add_typer(bench_app, name="bench")
eval_app = typer.Typer(help="Evaluations, judged by the simulator's ground truth.", no_args_is_help=True)
app.add_typer(eval_app, name="eval")

out = Console(highlight=False)
err = Console(stderr=True, highlight=False)


@app.callback()
def _root(
    threads: Annotated[
        int | None,
        typer.Option(
            "--threads",
            envvar="EMBER_TAMP_THREADS",
            min=1,
            help="CPU threads torch may use (default: one per core). Give each of several "
            "evaluations or trainings run side by side its share, e.g. 1 each on 2 cores: "
            "without it they contend and run several times slower.",
        ),
    ] = None,
) -> None:
    """Options every command takes, given before it: ``ember-tamp --threads 1 eval skills ...``."""
    if threads is None:
        return
    for var in ("OMP_NUM_THREADS", "MKL_NUM_THREADS"):  # read when torch loads (commands import it late)
        os.environ[var] = str(threads)
    torch = sys.modules.get("torch")
    if torch is not None:  # already loaded (an embedding program, the tests)
        torch.set_num_threads(threads)


F = TypeVar("F", bound=Callable[..., Any])


def _kind(e: EmberError) -> str:
    return ExitCode(e.exit_code).name.lower().replace("_", "-")


def handles_errors(fn: F) -> F:
    """Turn EmberError into a message and its exit code, and anything else into exit 1."""

    @functools.wraps(fn)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        as_json = bool(kwargs.get("as_json"))
        try:
            return fn(*args, **kwargs)
        except EmberError as e:
            if as_json:
                payload: dict[str, Any] = {"kind": _kind(e), "message": str(e)}
                if isinstance(e, BadInput):
                    payload["problems"] = [
                        {"file": str(p.path) if p.path else None, "line": p.line, "message": p.message, "hint": p.hint}
                        for p in e.problems
                    ]
                if isinstance(e, Unsolvable):
                    payload["unreachable"] = list(e.unreachable)
                print(json.dumps({"error": payload}))
            label = {ExitCode.BAD_INPUT: "error", ExitCode.UNSOLVABLE: "unsolvable", ExitCode.TIMEOUT: "time-out"}
            prefix = label.get(e.exit_code, "error")
            for line in str(e).splitlines():
                err.print(f"[bold red]{prefix}:[/] {line}", markup=True, soft_wrap=True)
            raise typer.Exit(int(e.exit_code)) from None
        except (typer.Exit, typer.Abort, KeyboardInterrupt):
            raise
        except Exception as e:  # a bug: say so plainly; the traceback is for developers
            if os.environ.get("EMBER_TAMP_DEBUG"):
                traceback.print_exc()
            err.print(
                f"internal error: {type(e).__name__}: {e} (set EMBER_TAMP_DEBUG=1 for the traceback)", markup=False
            )
            raise typer.Exit(int(ExitCode.INTERNAL)) from None

    return wrapper  # type: ignore[return-value]


GoalOpt = Annotated[Path, typer.Option("--goal", "-g", help="PDDL problem file, e.g. goals/rearrange.pddl.")]
DomainOpt = Annotated[Path, typer.Option("--domain", "-d", help="PDDL domain file.")]
PlannerOpt = Annotated[str, typer.Option("--planner", "-p", help="Search engine: pyperplan or fast-downward.")]
JsonOpt = Annotated[bool, typer.Option("--json", help="Print one JSON object instead of a table.")]
TimeoutOpt = Annotated[float, typer.Option("--timeout", help="Planner time limit in seconds.", min=0.001)]
SkillsOpt = Annotated[
    list[Path] | None,
    typer.Option(
        "--skills",
        help="A folder of <name>.yaml skill files (default skills/), or one skill's file, which replaces that skill "
        "of skills/; repeat to combine, later ones replacing earlier skills of the same name.",
    ),
]


@app.command()
@handles_errors
def plan(
    goal: GoalOpt,
    domain: DomainOpt = Path("domain/ember.pddl"),
    planner: PlannerOpt = "pyperplan",
    timeout: TimeoutOpt = 30.0,
    as_json: JsonOpt = False,
) -> None:
    """Find a shortest validated plan for a goal (exit 3 if unsolvable, 4 on time-out)."""
    import time

    from ember_tamp.planning.service import PlanningService

    t0 = time.perf_counter()
    service = PlanningService(paths.resolve(domain), paths.resolve(goal), planner=planner)
    result = service.plan(timeout_s=timeout)
    seconds = {**service.setup_seconds, **result.seconds, "wall": time.perf_counter() - t0}
    if as_json:
        payload = result.to_json()
        payload["seconds"] = {k: round(v, 6) for k, v in seconds.items()}
        payload["problem"] = service.problem.name
        print(json.dumps(payload))
        return
    from rich.table import Table

    table = Table(
        title=f"{service.problem.name}: {result.length} skills, {result.unique_skills} unique", title_justify="left"
    )
    table.add_column("#", justify="right")
    table.add_column("skill")
    table.add_column("arguments")
    for i, step in enumerate(result.steps, start=1):
        table.add_row(str(i), step.action, " ".join(step.args))
    out.print(table)
    kind = "shortest" if result.optimal else "satisficing"
    out.print(f"{kind} plan by {result.planner}, validated by unified-planning, in {seconds['wall'] * 1000:.0f} ms")


@bench_app.command("plan")
@handles_errors
def bench_plan(
    goal: GoalOpt = Path("goals/rearrange.pddl"),
    domain: DomainOpt = Path("domain/ember.pddl"),
    repeats: Annotated[int, typer.Option(help="Rounds over the plan's states.", min=1)] = 20,
    as_json: JsonOpt = False,
) -> None:
    """Replanning with the service against re-parsing per call; the cold `plan` command."""
    from ember_tamp.bench.plan import run

    report = run(paths.resolve(domain), paths.resolve(goal), repeats=repeats)
    _report(report, as_json)


ObjectsOpt = Annotated[str, typer.Option("--objects", help="Object split: train, val or test (novel).")]
SeedOpt = Annotated[int, typer.Option("--seed", help="Seed of the start state.")]


def _check_split(split: str) -> None:
    from ember_tamp.errors import closest

    if split not in ("train", "val", "test"):
        raise BadInput(
            Problem(
                f"unknown object split {split!r}; splits are train, val, test",
                hint=closest(split, ("train", "val", "test")),
            )
        )


@app.command("check")
@handles_errors
def check_command(
    domain: DomainOpt = Path("domain/ember.pddl"), skills: SkillsOpt = None, as_json: JsonOpt = False
) -> None:
    """Hold the domain against the grounding registry and the skills; exit 2 on any mismatch."""
    _require_clean(paths.resolve(domain), as_json, report_clean=True, skills=_skills(skills))


def _skills(given: list[Path] | None) -> tuple[Path, ...]:
    """The folders and files of --skills, resolved (skills/ when none is given)."""
    from ember_tamp.skillspec import skill_sources

    return skill_sources([paths.resolve(p) for p in given] if given else paths.SKILLS)


def _require_clean(
    domain: Path, as_json: bool, report_clean: bool = False, skills: tuple[Path, ...] = (paths.SKILLS,)
) -> None:
    from ember_tamp.check import check

    spec, findings = check(domain, skills=skills)
    if as_json and (findings or report_clean):
        print(json.dumps({"domain": spec.name, "problems": [f.__dict__ for f in findings]}))
    if findings:
        from rich.table import Table

        table = Table(title=f"{len(findings)} problem(s) with domain {spec.name} ({domain})", title_justify="left")
        for col in ("registry", "name", "problem", "closest valid"):
            table.add_column(col)
        for f in findings:
            table.add_row(f.registry, f.name, f.problem, f.hint or "")
        err.print(table)
        raise typer.Exit(int(ExitCode.BAD_INPUT))
    if report_clean and not as_json:
        out.print(f"domain {spec.name}: every predicate is grounded and every action has a skill")


WeightsOpt = Annotated[Path, typer.Option("--weights", "-w", help="Trained weights (safetensors).")]
DEFAULT_WEIGHTS = Path("weights/ember.safetensors")
HeadsOpt = Annotated[
    Path, typer.Option("--heads", help="Grounding heads for the registry's `head: true` atoms (train-grounding).")
]
DEFAULT_HEADS = Path("weights/grounding.safetensors")
StagesOpt = Annotated[
    bool,
    typer.Option("--stages", help="Read every atom by the skills' stage classifiers (the paper's binding), no heads."),
]
GroundAtOpt = Annotated[
    str | None,
    typer.Option(
        "--ground-at",
        help="Where the state is grounded after a skill: home (the paper's: the arm home first), end "
        "(the skill's last frame, then the arm goes home), both (each atom from the likelier of the two) or "
        "split (an atom whose binding says `home: false` from the skill's last frame, the rest at home); "
        "default: the executive's, both (docs/execution.md).",
    ),
]
RegistryOpt = Annotated[
    Path | None, typer.Option("--registry", help="A grounding registry (default: domain/grounding.yaml).")
]


def _grounder(
    weights: Path, domain_sha256: str, heads: Path, stages: bool, registry: Path | None = None, **kwargs: Any
) -> Any:
    """The grounder of the weights' classifiers and, unless ``stages``, the grounding heads."""
    from ember_tamp.grounding.grounder import Grounder
    from ember_tamp.grounding.registry import GROUNDING_YAML, load_registry

    bindings = load_registry(GROUNDING_YAML if registry is None else paths.resolve(registry))
    return Grounder.from_checkpoint(
        weights, domain_sha256, bindings, heads=None if stages else paths.resolve(heads), **kwargs
    )


def _grounding_context(
    heads: Path, stages: bool, ground_at: str = "home", registry: Path | None = None
) -> dict[str, Any]:
    """What a trial log records of the grounding, so that trials read another way are not mixed in.

    ``ground_at`` only where it is not ``home`` and ``registry`` only where one is given, so that
    a log written before they existed (every run grounded at home) still resumes.
    """
    from ember_tamp.triallog import file_sha256

    path = paths.resolve(heads)
    context: dict[str, Any] = {"grounding": "stages" if stages else (file_sha256(path) if path.exists() else str(path))}
    if ground_at != "home":
        context["ground_at"] = ground_at
    if registry is not None:
        context["registry"] = file_sha256(paths.resolve(registry))
    return context


def _weights(path: Path) -> Path:
    resolved = paths.resolve(path)
    if not resolved.exists():
        raise BadInput(
            Problem(
                f"no trained weights at {path}: train them with `ember-tamp train --all --config "
                "configs/ember-cpu.yaml` (they land in runs/ember/model.safetensors) and pass --weights, "
                "or ship them to weights/ember.safetensors with `ember-tamp export`",
                hint=nearest_file(path, paths.ROOT / "weights"),
            )
        )
    return resolved


@app.command()
@handles_errors
def ground(
    image: Annotated[Path, typer.Option("--image", "-i", help="PNG of the cameras side by side (as `render` writes).")],
    weights: WeightsOpt = DEFAULT_WEIGHTS,
    domain: DomainOpt = Path("domain/ember.pddl"),
    unknown: Annotated[str | None, typer.Option("--unknown", help="An unknown band, e.g. 0.35,0.65.")] = None,
    heads: HeadsOpt = DEFAULT_HEADS,
    stages: StagesOpt = False,
    as_json: JsonOpt = False,
) -> None:
    """Every grounded atom of an observation, with its probability and truth value."""
    from ember_tamp.grounding.belief import hidden_by, visible
    from ember_tamp.grounding.calibration import calibration_path
    from ember_tamp.learning.checkpoint import read_metadata
    from ember_tamp.observation import read_frame
    from ember_tamp.planning.domain import load_domain

    domain_path = paths.resolve(domain)
    _require_clean(domain_path, as_json=False)
    band = _band(unknown)
    path = _weights(weights)
    meta = read_metadata(path)
    n, size = meta["input_shape"][0], meta["input_shape"][1]
    obs, notes = read_frame(image, n, size)
    for note in notes:
        err.print(f"note: {image}: {note}")
    grounder = _grounder(path, load_domain(domain_path).sha256, heads, stages, unknown=band)
    readings = grounder.ground(obs)
    read_true = frozenset(r.atom for r in readings if r.holds)
    seen = [visible(r.atom, read_true) for r in readings]  # by this frame's own readings of the doors
    calibrated = str(calibration_path(path)) if grounder.calibration else None
    if as_json:
        print(
            json.dumps(
                {
                    "image": str(image),
                    "cameras": meta["cameras"],
                    "calibration": calibrated,
                    "heads": None if grounder.heads is None else str(heads),
                    "notes": notes,
                    "atoms": [
                        {**r.to_json(), "by": by, "seen": v}
                        for r, by, v in zip(readings, grounder.sources, seen, strict=True)
                    ],
                }
            )
        )
        return
    from rich.table import Table

    title = f"{image} ({', '.join(meta['cameras'])}; read by {_read_by(grounder, heads, calibrated)})"
    table = Table(title=title, title_justify="left")
    for col in ("atom", "p", "holds", "read by", "seen"):
        table.add_column(col)
    for r, by, v in zip(readings, grounder.sources, seen, strict=True):
        where = "yes" if v else f"no: {hidden_by(r.atom)} read shut"
        table.add_row(r.atom, f"{r.p:.3f}", "unknown" if r.holds is None else str(r.holds).lower(), by, where)
    out.print(table)


def _read_by(grounder: Any, heads: Path | None = None, calibrated: str | None = None) -> str:
    """What reads a grounder's atoms, in words; with ``heads`` and ``calibrated``, naming their files."""
    words = []
    for source in dict.fromkeys(grounder.sources):
        if source == "heads":
            words.append("the grounding heads" + (f" {heads}, with their own calibration" if heads else ""))
        elif source == "stages":
            words.append("the stage classifiers" + (f", calibrated by {calibrated}" if calibrated else ""))
        else:
            words.append("entry points")
    return " and ".join(words)


def _band(text: str | None) -> tuple[float, float] | None:
    if text is None:
        return None
    try:
        lo, hi = (float(x) for x in text.split(","))
    except ValueError:
        raise BadInput(Problem(f"--unknown expects two probabilities like 0.35,0.65, got {text!r}")) from None
    if not 0 <= lo < 0.5 < hi <= 1:
        raise BadInput(Problem(f"--unknown must straddle 0.5 within [0, 1], got {text!r}"))
    return lo, hi


@app.command()
@handles_errors
def run(
    goal: GoalOpt = Path("goals/rearrange.pddl"),
    seed: SeedOpt = 0,
    objects: ObjectsOpt = "test",
    executor: Annotated[
        str, typer.Option("--executor", "-e", help="ember (learned), a comparison method, or oracle.")
    ] = "ember",
    grounding: Annotated[
        str | None,
        typer.Option(
            "--grounding",
            help="classifiers or truth (default: classifiers for learned executors, truth for the oracle).",
        ),
    ] = None,
    weights: WeightsOpt = DEFAULT_WEIGHTS,
    heads: HeadsOpt = DEFAULT_HEADS,
    stages: StagesOpt = False,
    perturb: Annotated[str | None, typer.Option("--perturb", help="drop, close or move, applied mid-task.")] = None,
    no_replan: Annotated[
        bool,
        typer.Option("--no-replan", help="The paper's Ablation 2: each skill runs 100 steps, no success detection."),
    ] = False,
    video: Annotated[
        Path | None, typer.Option("--video", help="Write a video (MP4 with imageio-ffmpeg, else GIF).")
    ] = None,
    trace: Annotated[Path | None, typer.Option("--trace", help="Write a JSONL record of every step.")] = None,
    mpc: MpcOpt = None,
    stop: StopOpt = None,
    ground_at: GroundAtOpt = None,
    registry: RegistryOpt = None,
    domain: DomainOpt = Path("domain/ember.pddl"),
    skills_dir: SkillsOpt = None,
    as_json: JsonOpt = False,
) -> None:
    """Algorithm 2: ground, plan, run a skill, ground again, replan when the world surprises, until the goal holds."""
    import numpy as np

    from ember_tamp.errors import closest
    from ember_tamp.execution.executive import Executive, check_ground_at
    from ember_tamp.execution.registry import LEARNED_METHODS, executor_class
    from ember_tamp.planning.service import PlanningService
    from ember_tamp.skillspec import load_skills
    from sim import samplers
    from sim.config import load_config
    from sim.scene import DeskScene

    _check_split(objects)
    if perturb is not None and perturb not in ("drop", "close", "move"):
        raise BadInput(
            Problem(
                f"unknown perturbation {perturb!r}; perturbations are drop, close, move",
                hint=closest(perturb, ("drop", "close", "move")),
            )
        )
    ground_at = check_ground_at(ground_at)  # before the trace file is opened
    mpc_update = _mpc(mpc, stop)
    domain_path = paths.resolve(domain)
    _require_clean(domain_path, as_json=False, skills=_skills(skills_dir))
    service = PlanningService(domain_path, paths.resolve(goal))
    cls = executor_class(executor)
    learned = executor in LEARNED_METHODS
    grounding = grounding or ("classifiers" if learned else "truth")
    cameras = load_config().cameras.default
    grounder = None
    ex = None if learned else cls()
    if learned or grounding == "classifiers":
        path = _weights(weights)
        grounder = _grounder(path, service.domain.sha256, heads, stages, registry)
        cameras = grounder.cameras
        if learned:  # the same weights hold the skills: load them once
            ex = cls(path, service.domain.sha256, method=executor, seed=seed, model=grounder.model, mpc=mpc_update)
    assert ex is not None  # learned executors were made with the grounder, from the same weights
    with DeskScene(cameras=cameras) as scene:
        types = {o: t for o, t in service.problem.objects.items() if t in ("item", "marker")}
        samplers.sample_init(scene, service.problem.init, types, np.random.default_rng(seed), objects)
        writer = None
        if video is not None:
            from ember_tamp.execution.video import VideoWriter

            writer = VideoWriter(video)
        trace_fh = open(trace, "w") if trace is not None else None  # noqa: SIM115 (closed below)
        if trace_fh is not None:
            trace_fh.write(
                json.dumps(
                    {
                        "kind": "header",
                        "goal": str(goal),
                        "domain": str(domain),
                        "seed": seed,
                        "objects": objects,
                        "executor": executor,
                        "grounding": grounding,
                        "perturb": perturb,
                        "replan": not no_replan,
                        "ground_at": ground_at,
                        "cameras": list(cameras),
                    }
                )
                + "\n"
            )
        done = {"skills": 0}

        def on_record(rec: dict[str, Any]) -> None:
            if trace_fh is not None:
                trace_fh.write(json.dumps(rec) + "\n")
            if writer is not None and rec["kind"] == "step":
                writer.add(scene, rec, f"skills run: {done['skills']}")

        def on_event(text: str) -> None:
            if text.startswith("(") or ": succeeded" in text or ": failed" in text:
                done["skills"] += 1
            (err if as_json else out).print(text, markup=False, soft_wrap=True)

        executive = Executive(
            scene,
            service,
            load_skills(_skills(skills_dir)),
            ex,
            grounding=grounding,
            grounder=grounder,
            replan=not no_replan,
            perturb=perturb,
            seed=seed,
            on_record=on_record,
            on_event=on_event,
            ground_at=ground_at,
        )
        try:
            result = executive.run()
        finally:
            if trace_fh is not None:
                trace_fh.close()
        written = writer.close() if writer is not None else None
    payload = result.to_json()
    if written is not None:
        payload["video"] = str(written)
    if as_json:
        print(json.dumps(payload))
        return
    read_by = "the simulator's truth" if grounding == "truth" or grounder is None else _read_by(grounder)
    out.print(
        f"goal {'reached' if result.success else 'NOT reached'} by ground truth; "
        f"{'believed reached' if result.believed_success else 'not believed reached'} as read by {read_by}; "
        f"{result.skills_executed} skills, {result.replans} replans, {result.steps}/{result.budget} steps, "
        f"{result.seconds:.1f} s" + (f"; video {written}" if written else "")
    )


@app.command()
@handles_errors
def render(
    task: Annotated[
        str, typer.Option("--task", "-t", help="A task (rearrange, ...) or a skill row (open-cabinet, ...).")
    ],
    out_path: Annotated[Path, typer.Option("--out", "-o", help="PNG of the cameras side by side.")] = Path("frame.png"),
    seed: SeedOpt = 0,
    objects: ObjectsOpt = "test",
    view: Annotated[
        Path | None, typer.Option("--view", help="Also write a larger view of the scene, for people.")
    ] = None,
    cameras: Annotated[
        str | None, typer.Option("--cameras", help="Comma-separated cameras (default: the scene's four).")
    ] = None,
    as_json: JsonOpt = False,
) -> None:
    """Render the observation a user would ground, from a seeded start of a task or skill."""
    import numpy as np

    from ember_tamp.observation import tile, write_image
    from sim import samplers, truth
    from sim.scene import DeskScene

    _check_split(objects)
    names = samplers.TASKS + samplers.SKILL_ROWS
    if task not in names:
        from ember_tamp.errors import closest

        raise BadInput(
            Problem(
                f"unknown task or skill row {task!r}; tasks are {', '.join(samplers.TASKS)}", hint=closest(task, names)
            )
        )
    cams = tuple(c.strip() for c in cameras.split(",")) if cameras else None
    _check_cameras(cams)
    with DeskScene(cameras=cams) as scene:
        rng = np.random.default_rng(seed)
        if task in samplers.TASKS:
            samplers.sample_task(scene, task, rng, objects)
        else:
            samplers.sample_skill(scene, task, rng, objects)
        write_image(out_path, tile(scene.render()))
        if view is not None:
            write_image(view, scene.render_view())
        atoms = sorted(truth.ground_truth(scene))
        used = list(scene.cameras)
    from ember_tamp.grounding.registry import load_registry

    observable = sorted({b.atom for b in load_registry() for a in atoms if b.matches(a)})
    if as_json:
        payload = {
            "image": str(out_path),
            "cameras": used,
            "ground_truth": {"atoms": atoms, "location_level": observable},
        }
        if view is not None:
            payload["view"] = str(view)
        print(json.dumps(payload))
        return
    out.print(f"wrote {out_path} ({', '.join(used)})" + (f" and {view}" if view else ""))
    out.print("true atoms: " + (" ".join(atoms) if atoms else "(none)"))


def oracle_actions() -> tuple[str, ...]:
    from sim.oracle import ORACLES

    return tuple(ORACLES)


def _check_cameras(cams: tuple[str, ...] | None) -> None:
    from ember_tamp.errors import closest
    from sim.config import CAMERAS

    for c in cams or ():
        if c not in CAMERAS:
            raise BadInput(Problem(f"unknown camera {c!r}; cameras are {', '.join(CAMERAS)}", hint=closest(c, CAMERAS)))


@app.command()
@handles_errors
def examples(
    skill: Annotated[str, typer.Option("--skill", "-s", help="Skill name (skills/<name>.yaml).")],
    count: Annotated[int, typer.Option("--count", "-n", help="Examples per stage.", min=1)] = 100,
    objects: ObjectsOpt = "train",
    seed: SeedOpt = 0,
    out_dir: Annotated[
        Path | None, typer.Option("--out", help="Folder for the stage folders (default skills/<name>/examples).")
    ] = None,
    skills: SkillsOpt = None,
    wander: Annotated[
        int,
        typer.Option(
            "--wander",
            min=0,
            help="After the oracle, up to this many random arm moves whose frames, while the success holds, "
            "are final-stage examples too (0: the oracle's frames only, as for the shipped weights).",
        ),
    ] = 0,
    scatter: Annotated[
        int,
        typer.Option(
            "--scatter",
            min=0,
            help="Up to this many final-stage examples photographed in states the robot visits while it learns "
            "(random actions from any skill's start) instead of at the end of the skill (docs/sim.md).",
        ),
    ] = 0,
    staged: Annotated[
        int,
        typer.Option(
            "--staged",
            min=0,
            help="Up to this many final-stage examples photographed where the skill's own trajectories go "
            "(random actions from its own starts), the drawer or door set to success there (docs/sim.md).",
        ),
    ] = 0,
    as_json: JsonOpt = False,
) -> None:
    """Render example images of success for each stage of a skill (the simulator stands in for the person)."""
    from rich.progress import Progress

    from ember_tamp.skillspec import find_skill
    from sim.examples import generate
    from sim.scene import DeskScene

    _check_split(objects)
    spec = find_skill(skill, _skills(skills))
    _check_when(spec)
    if spec.action not in oracle_actions():
        raise BadInput(
            Problem(
                f"the simulator has no oracle for action {spec.action!r} to render examples with; "
                f"point `examples:` in {spec.path} at a folder of your own images instead"
            )
        )
    if out_dir is not None:
        spec = spec.model_copy(update={"examples": str(out_dir.resolve())})
    with DeskScene() as scene, Progress(console=err, transient=True) as bar:
        tasks = {s.name: bar.add_task(s.name, total=count) for s in spec.stages}

        def show(counts: dict[str, int]) -> None:
            for name, n in counts.items():
                bar.update(tasks[name], completed=n)

        counts = generate(
            spec, count, scene, split=objects, seed=seed, progress=show, wander=wander, scatter=scatter, staged=staged
        )
    dirs = {s.name: str(spec.examples_dir(s.name)) for s in spec.stages}
    if as_json:
        print(json.dumps({"skill": spec.name, "examples": counts, "folders": dirs}))
        return
    for name, n in counts.items():
        out.print(f"{name:>16}: {n} examples in {dirs[name]}")


def _check_when(spec: SkillSpec) -> None:
    """Every stage's ``when`` lines in sim/stages.py's vocabulary, or BadInput naming each bad line."""
    from ember_tamp.errors import closest
    from sim.stages import CONDITIONS, check_when

    text = spec.path.read_text().splitlines() if spec.path and spec.path.exists() else []
    problems = []
    for stage in spec.stages:
        for line in stage.when:
            message = check_when(line)
            if message:
                at = next((i + 1 for i, t in enumerate(text) if line in t), None)
                head = line.split(" ", 1)[0]
                hint = None if head in CONDITIONS else closest(head, CONDITIONS)
                problems.append(Problem(f"stage {stage.name}: {message}", spec.path, at, hint))
    if problems:
        raise BadInput(problems)


MethodsOpt = Annotated[
    str,
    typer.Option(
        "--methods",
        "--executor",
        "-e",
        help="Comma-separated: oracle (privileged reference), ember, ember-no-dynamics, ember-no-vae, bee, "
        "ember-skill-reward; `eval skills` also random (uniformly random actions, a reference); `eval tasks` "
        "also ember-no-replan (Ablation 2) and oracle-grounded (the oracle's skills, the learned grounding).",
    ),
]
MpcOpt = Annotated[
    str | None,
    typer.Option(
        "--mpc",
        help="Eq. 5's search for every skill: paper (m0 150 x m1 200 Q evaluations, L 5) or fast (value head), "
        "and/or name=value settings, comma-separated (L=2, m0=300: docs/learning.md); default: the weights' "
        "own, with each skill's YAML over them.",
    ),
]
StopOpt = Annotated[
    str | None,
    typer.Option(
        "--stop",
        help="When a learned skill is done: paper (its last stage's classifier fires once, Algorithm 2), or "
        "any of n=K (on K consecutive frames), in-order (once its stages have led it to the last) and grounding "
        "(the planner's grounding reads its action's effects, in place of the classifier), joined by commas; "
        "default: each skill's own (mpc.stop_frames, mpc.stop_in_order, mpc.stop_by in its YAML).",
    ),
]
OutOpt = Annotated[
    Path | None, typer.Option("--out", help="Merge the results into this JSON file (e.g. docs/results/skills.json).")
]
LogOpt = Annotated[
    Path | None,
    typer.Option(
        "--log",
        help="Record every trial in this JSONL file as it ends; rerun with it to resume a stopped evaluation "
        "(trials of the same method, objects, seed and weights are not rerun).",
    ),
]


def _trial_log(path: Path | None, context: dict[str, Any], weights: Path | None) -> Any:
    """The ``--log`` of an evaluation (None without one); its unreadable lines are reported."""
    if path is None:
        return None
    from ember_tamp.triallog import TrialLog, file_sha256

    log = TrialLog(path, {**context, "weights": file_sha256(weights) if weights is not None else None})
    for problem in log.problems:
        err.print(f"[yellow]log:[/] {problem}")
    if len(log):
        held = f"{path}: {len(log)} trials of {context['method']} recorded there"
        err.print(f"{held}; those run with the same skills' settings are not rerun")
    return log


def _methods(text: str, extra: tuple[str, ...] = ()) -> list[str]:
    from ember_tamp.errors import closest
    from ember_tamp.execution.registry import LEARNED_METHODS

    known = ("oracle", *LEARNED_METHODS, *extra)
    chosen = [m.strip() for m in text.split(",") if m.strip()]
    for m in chosen:
        if m not in known:
            raise BadInput(Problem(f"unknown executor {m!r}; executors are {', '.join(known)}", hint=closest(m, known)))
    return chosen


def _check_methods(model: Any, methods: list[str]) -> None:
    """Refuse, before any trial runs, a learned method the weights have no networks for."""
    from ember_tamp.evaluation import REFERENCES
    from ember_tamp.execution.tasks import task_method
    from ember_tamp.learning.policy import check_method

    for m in methods:
        executor = task_method(m).executor  # Table 2's own methods run an executor's networks, or none
        if executor not in REFERENCES:
            check_method(model, executor)


def _mpc(mode: str | None, stop: str | None = None) -> dict[str, Any] | None:
    from ember_tamp.learning.config import mpc_option, stop_rule

    update = (mpc_option(mode) if mode is not None else {}) | (stop_rule(stop) if stop is not None else {})
    return update or None


def _stops_by_grounding(skills: dict[str, Any], names: list[str], model: Any, mpc: dict[str, Any] | None) -> bool:
    """Whether any of the named skills stops when the planner's grounding reads its effects (mpc.stop_by)."""
    from ember_tamp.learning.trainer import skill_config

    return any(skill_config(skills[n], model.cfg, mpc).mpc.stop_by == "grounding" for n in dict.fromkeys(names))


def _merge_results(path: Path, results: dict[str, Any]) -> None:
    """Merge ``{method: {row: ...}}`` into a results file, written atomically."""
    from ember_tamp.atomic import write_text

    doc: dict[str, Any] = json.loads(path.read_text()) if path.exists() else {}
    for method, rows in results.items():
        doc.setdefault(method, {}).update(rows)
    path.parent.mkdir(parents=True, exist_ok=True)
    write_text(path, json.dumps(doc, indent=1, sort_keys=True) + "\n")


def _advance(bar: Any, job: Any, method: str) -> Callable[[str, int, int], None]:
    """A progress callback: one trial done, the running tally in the bar's description."""

    def advance(row: str, i: int, wins: int) -> None:
        bar.update(job, advance=1, description=f"{method} {row} {wins}/{i}")

    return advance


def _results_table(title: str, results: dict[str, dict[str, dict[str, int]]]) -> None:
    from rich.table import Table

    table = Table(title=title, title_justify="left")
    table.add_column("row")
    methods = list(results)
    for m in methods:
        table.add_column(m, justify="right")
    for row in next(iter(results.values())):
        cells = [f"{results[m][row]['successes']}/{results[m][row]['trials']}" for m in methods]
        table.add_row(row, *cells)
    out.print(table)


@eval_app.command("skills")
@handles_errors
def eval_skills(
    methods: MethodsOpt = "ember",
    trials: Annotated[int, typer.Option("--trials", help="Trials per row.", min=1)] = 20,
    objects: ObjectsOpt = "test",
    seed: SeedOpt = 0,
    rows: Annotated[
        str | None, typer.Option("--rows", help="Comma-separated rows (default: all 17 of Table 1).")
    ] = None,
    weights: WeightsOpt = DEFAULT_WEIGHTS,
    mpc: MpcOpt = None,
    stop: StopOpt = None,
    heads: HeadsOpt = DEFAULT_HEADS,
    stages: StagesOpt = False,
    out_file: OutOpt = None,
    log_file: LogOpt = None,
    domain: DomainOpt = Path("domain/ember.pddl"),
    skill: Annotated[
        str | None,
        typer.Option(
            "--skill",
            "-s",
            help="Evaluate this skill (e.g. a new one) on its own rows (or --rows), judged by its own action.",
        ),
    ] = None,
    skills_dir: SkillsOpt = None,
    as_json: JsonOpt = False,
) -> None:
    """Table 1: successes per skill row from seeded starts, by the simulator's ground truth."""
    from rich.progress import Progress

    from ember_tamp.errors import closest
    from ember_tamp.evaluation import REFERENCES, evaluate_skills
    from ember_tamp.planning.domain import load_domain
    from ember_tamp.skillspec import load_skills
    from sim.samplers import SKILL_ROWS

    _check_split(objects)
    chosen_methods = _methods(methods, extra=("random",))
    mpc_update = _mpc(mpc, stop)
    sources = _skills(skills_dir)
    skills = load_skills(sources)
    if skill is not None and skill not in skills:
        where = ", ".join(str(s) for s in sources)
        raise BadInput(Problem(f"no skill {skill!r} in {where}", hint=closest(skill, skills)))
    default_rows = skills[skill].rows if skill is not None else SKILL_ROWS
    chosen = tuple(r.strip() for r in rows.split(",")) if rows else default_rows
    for wanted in chosen:
        if wanted not in SKILL_ROWS:
            raise BadInput(Problem(f"unknown skill row {wanted!r}", hint=closest(wanted, SKILL_ROWS)))
    spec = load_domain(paths.resolve(domain))
    model = None
    if any(m not in REFERENCES for m in chosen_methods):
        from ember_tamp.learning import checkpoint

        model = checkpoint.load(_weights(weights), spec.sha256)[0]
        _check_methods(model, chosen_methods)
    grounder, grounding = None, {}
    if model is not None and _stops_by_grounding(
        skills, [skill] if skill else [r.split("/")[0] for r in chosen], model, mpc_update
    ):
        grounder = _grounder(_weights(weights), spec.sha256, heads, stages)  # the planner's, which those skills stop on
        grounding = _grounding_context(heads, stages)
    results: dict[str, dict[str, dict[str, int]]] = {}
    with Progress(console=err, transient=True) as bar:
        job = bar.add_task("trials", total=len(chosen) * trials * len(chosen_methods))
        for method in chosen_methods:
            context = {"table": "skills", "method": method, "objects": objects, "seed": seed, "mpc": mpc_update}
            context |= grounding if method not in REFERENCES else {}
            read = [str(s.resolve()) for s in sources]
            if skill is not None or read != [str(paths.SKILLS.resolve())]:  # the shipped skills' logs as before
                context |= {"skill": skill, "skills": read[0] if len(read) == 1 else read}
            results[method] = evaluate_skills(
                spec,
                chosen,
                trials,
                objects,
                seed,
                method,
                progress=_advance(bar, job, method),
                model=model,
                skills=skills,
                mpc=mpc_update,
                log=_trial_log(log_file, context, None if method in REFERENCES else _weights(weights)),
                skill=skill,
                grounder=grounder,
            )
    if out_file is not None:
        _merge_results(out_file, results)
    if as_json:
        print(json.dumps(results))
        return
    _results_table(f"Table 1 on {objects} objects, {trials} trials per row (seed {seed})", results)


@eval_app.command("tasks")
@handles_errors
def eval_tasks(
    methods: MethodsOpt = "ember",
    trials: Annotated[int, typer.Option("--trials", help="Trials per goal.", min=1)] = 20,
    objects: ObjectsOpt = "test",
    seed: SeedOpt = 0,
    goals: Annotated[
        str | None, typer.Option("--goals", help="Comma-separated goal files (default: the three in goals/).")
    ] = None,
    weights: WeightsOpt = DEFAULT_WEIGHTS,
    heads: HeadsOpt = DEFAULT_HEADS,
    stages: StagesOpt = False,
    ground_at: GroundAtOpt = None,
    registry: RegistryOpt = None,
    out_file: OutOpt = None,
    log_file: LogOpt = None,
    mpc: MpcOpt = None,
    stop: StopOpt = None,
    domain: DomainOpt = Path("domain/ember.pddl"),
    skills_dir: SkillsOpt = None,
    as_json: JsonOpt = False,
) -> None:
    """Table 2: the long-horizon goals, 100 x K* steps each, judged by the simulator's ground truth."""
    from rich.progress import Progress

    from ember_tamp.execution.executive import check_ground_at
    from ember_tamp.execution.tasks import TASK_ONLY_METHODS, evaluate_tasks, task_method
    from ember_tamp.skillspec import load_skills

    _check_split(objects)
    ground_at = check_ground_at(ground_at)
    chosen_methods = _methods(methods, extra=tuple(TASK_ONLY_METHODS))
    mpc_update = _mpc(mpc, stop)
    goal_files = (
        [paths.resolve(Path(g.strip())) for g in goals.split(",")]
        if goals
        else sorted(paths.resolve(Path("goals")).glob("*.pddl"))
    )
    for g in goal_files:
        if not g.exists():
            raise BadInput(Problem("no such goal file", g, hint=nearest_file(g, paths.GOALS)))
    domain_path = paths.resolve(domain)
    _require_clean(domain_path, as_json=False, skills=_skills(skills_dir))
    grounder = model = None
    if any(task_method(m).grounded for m in chosen_methods):
        from ember_tamp.planning.domain import load_domain

        grounder = _grounder(_weights(weights), load_domain(domain_path).sha256, heads, stages, registry)
        model = grounder.model
        _check_methods(model, chosen_methods)
    skills = load_skills(_skills(skills_dir))
    results: dict[str, dict[str, dict[str, Any]]] = {}
    with Progress(console=err, transient=True) as bar:
        job = bar.add_task("trials", total=len(goal_files) * trials * len(chosen_methods))
        for method in chosen_methods:
            results[method] = {}
            context = {"table": "tasks", "method": method, "objects": objects, "seed": seed}
            if objects != "test":  # drawn apart from the test starts since the forty-ninth session
                context["starts"] = "apart"  # (tasks.start_seed): an older log's trials are other starts
            grounded = task_method(method).grounded
            if grounded:
                context |= _grounding_context(heads, stages, ground_at, registry)
                context |= {"mpc": mpc_update} if mpc_update else {}
            log = _trial_log(log_file, context, _weights(weights) if grounded else None)
            for goal in goal_files:  # a goal at a time, each merged once done: a stopped run keeps its goals
                results[method] |= evaluate_tasks(
                    domain_path,
                    [goal],
                    method,
                    trials,
                    objects,
                    seed,
                    skills,
                    model=model,
                    grounder=grounder,
                    progress=_advance(bar, job, method),
                    log=log,
                    mpc=mpc_update,
                    ground_at=ground_at,
                )
                if out_file is not None:
                    _merge_results(out_file, {method: {goal.stem: results[method][goal.stem]}})
    if as_json:
        print(json.dumps(results))
        return
    _results_table(f"Table 2 on {objects} objects, {trials} trials per goal (seed {seed})", results)


@eval_app.command("grounding")
@handles_errors
def eval_grounding(
    weights: WeightsOpt = DEFAULT_WEIGHTS,
    objects: ObjectsOpt = "test",
    seed: SeedOpt = 0,
    trials: Annotated[int, typer.Option("--trials", help="Episodes per skill row and task.", min=1)] = 3,
    errors: Annotated[
        Path | None,
        typer.Option(
            "--errors",
            help="Folder for the frames the classifiers misread, as NNNN.png, listed in its audit-frames.txt (an "
            "earlier audit's listed frames there are removed first; numbered PNGs no audit listed stop the audit, "
            "exit 2). By default a folder of runs/grounding-errors/ named by the draw and the heads, so audits of "
            "other draws or heads never share one.",
        ),
    ] = None,
    domain: DomainOpt = Path("domain/ember.pddl"),
    uncalibrated: Annotated[
        bool, typer.Option("--uncalibrated", help="Ignore the calibration beside the weights (the raw logits).")
    ] = False,
    heads: HeadsOpt = DEFAULT_HEADS,
    stages: StagesOpt = False,
    run: Annotated[
        Path | None,
        typer.Option(
            "--run",
            help="Read a training run's own frames (its D, with the simulator's record of the truth) instead of "
            "scripted held-out states; --objects, --seed and --trials then do not apply.",
        ),
    ] = None,
    skill: Annotated[str | None, typer.Option("--skill", help="With --run: only this skill's trajectories.")] = None,
    every: Annotated[int, typer.Option("--every", help="With --run: every this many frames.", min=1)] = 4,
    as_json: JsonOpt = False,
) -> None:
    """Per-atom precision, recall and F1 of the classifiers against ground truth, on held-out states."""
    from ember_tamp.grounding import calibration
    from ember_tamp.grounding.audit import audit, collect, earlier_frames, from_run
    from ember_tamp.planning.domain import load_domain

    if run is None:
        _check_split(objects)  # with --run the frames are the run's own: no split applies
    if skill is not None and run is None:
        raise BadInput(Problem("--skill names a skill of a training run's frames; give the run with --run"))
    domain_path = paths.resolve(domain)
    _require_clean(domain_path, as_json=False)
    grounder = _grounder(_weights(weights), load_domain(domain_path).sha256, heads, stages, calibrated=not uncalibrated)
    if errors is None:
        label = _audit_label(objects, seed, trials, run, skill, every, heads, stages)
        errors = Path("runs/grounding-errors") / (label + ("-uncalibrated" if uncalibrated else ""))
    earlier_frames(errors)  # a folder that holds frames no audit wrote is refused before the states are drawn
    if run is None:
        states, read_on = collect(grounder.cameras, objects, seed, trials), f"{objects} states"
    else:
        states = from_run(paths.resolve(run), grounder.cameras, skill, every)
        read_on = f"frames of {run}'s own trajectories" + (f" ({skill})" if skill else "")
    report = audit(grounder, states, errors)
    if run is not None:
        report |= {"run": str(run), "skill": skill, "every": every}
    report["calibration"] = calibration.to_json(grounder.calibration) or None
    report["heads"] = None if grounder.heads is None else str(heads)
    report["read_by"] = {b.atom: by for b, by in zip(grounder.bindings, grounder.sources, strict=True)}
    if as_json:
        print(json.dumps(report))
        return
    from rich.table import Table

    table = Table(title=f"grounding on {report['states']} {read_on}; misread frames in {errors}", title_justify="left")
    for col in ("atom", "read by", "precision", "recall", "F1", "positives", "judged"):
        table.add_column(col)
    for atom, r in report["atoms"].items():
        table.add_row(
            atom,
            report["read_by"][atom],
            f"{r['precision']:.3f}",
            f"{r['recall']:.3f}",
            f"{r['f1']:.3f}",
            str(r["positives"]),
            str(r["judged"]),
        )
    out.print(table)


def _audit_label(
    objects: str, seed: int, trials: int, run: Path | None, skill: str | None, every: int, heads: Path, stages: bool
) -> str:
    """The default misread-frames folder's name: the audit's draw (or run) and what read it."""
    drawn = f"{objects}-seed{seed}-trials{trials}" if run is None else f"run-{run.name}-{skill or 'all'}-every{every}"
    return f"{drawn}-{'stages' if stages else heads.stem}"


@app.command("calibrate")
@handles_errors
def calibrate(
    weights: WeightsOpt = DEFAULT_WEIGHTS,
    objects: ObjectsOpt = "val",
    seed: Annotated[int, typer.Option("--seed", help="Seed of the held-out states (the audit's is 0).")] = 1,
    trials: Annotated[int, typer.Option("--trials", help="Episodes per skill row and task.", min=1)] = 6,
    heads: Annotated[
        Path | None,
        typer.Option("--heads", help="Calibrate these grounding heads instead (their file is rewritten)."),
    ] = None,
    domain: DomainOpt = Path("domain/ember.pddl"),
    as_json: JsonOpt = False,
) -> None:
    """Fit each atom's calibration (Platt scaling) of the skills' classifiers; write <weights>.calibration.json.

    The grounding heads carry their own calibration (train-grounding fits it); `--heads PATH`
    fits it again on these states and rewrites it in their file, the weights untouched.
    """
    from ember_tamp import atomic
    from ember_tamp.grounding import calibration as calib
    from ember_tamp.grounding.audit import calibrate as fit_states
    from ember_tamp.grounding.audit import collect
    from ember_tamp.grounding.grounder import Grounder
    from ember_tamp.grounding.registry import load_registry
    from ember_tamp.learning import checkpoint
    from ember_tamp.planning.domain import load_domain
    from ember_tamp.triallog import file_sha256

    _check_split(objects)
    if objects == "test":
        raise BadInput(
            Problem("the audit reads the test objects; calibrating on them would grade the fit on itself", hint="val")
        )
    domain_path = paths.resolve(domain)
    _require_clean(domain_path, as_json=False)
    if heads is not None:
        _calibrate_heads(paths.resolve(heads), objects, seed, trials, as_json)
        return
    path = _weights(weights)
    model, _ = checkpoint.load(path, load_domain(domain_path).sha256)
    grounder = Grounder(model, load_registry())  # the classifiers' own logits, whatever file is beside them
    states = collect(grounder.cameras, objects, seed, trials)
    maps = fit_states(grounder, states)
    target = calib.calibration_path(path)
    provenance = {"objects": objects, "seed": seed, "trials": trials, "states": len(states)}
    atomic.write_text(target, calib.document(maps, file_sha256(path), **provenance))
    if as_json:
        print(json.dumps({"calibration": str(target), **provenance, "atoms": calib.to_json(maps)}))
        return
    from rich.table import Table

    table = Table(title=f"calibration on {len(states)} {objects} states, written to {target}", title_justify="left")
    for col in ("atom", "scale", "bias", "positives", "judged"):
        table.add_column(col)
    for atom, m in maps.items():
        table.add_row(atom, f"{m.scale:.3f}", f"{m.bias:+.3f}", str(m.positives), str(m.judged))
    out.print(table)


def _calibrate_heads(path: Path, objects: str, seed: int, trials: int, as_json: bool) -> None:
    """Refit the heads' Platt scaling on held-out states and rewrite it in their file."""
    from ember_tamp.grounding import heads as hd
    from ember_tamp.grounding.registry import load_registry

    net, meta = hd.read(path)
    bindings = [b for b in load_registry() if b.atom in meta["atoms"] and not b.entry_point]
    obs, labels = hd.held_out_states(tuple(meta["cameras"]), objects, seed, trials)
    platt, f1 = hd.calibrate(net, obs, labels, bindings)
    config = {"calibration": "states", "calibration_seed": seed, "calibration_trials": trials}
    hd.recalibrate(path, platt, config, calibration_states=len(labels), calibration_f1=f1)
    if as_json:
        print(json.dumps({"heads": str(path), "objects": objects, "seed": seed, "states": len(labels), "f1": f1}))
        return
    from rich.table import Table

    table = Table(title=f"{path}: calibration on {len(labels)} {objects} states", title_justify="left")
    for col in ("atom", "scale", "bias", "F1 there"):
        table.add_column(col)
    for atom, m in platt.items():
        f = f1[atom]
        table.add_row(atom, f"{m.scale:.3f}", f"{m.bias:+.3f}", "—" if f is None else f"{f:.3f}")
    out.print(table)


@app.command("train-grounding")
@handles_errors
def train_grounding(
    run_dir: Annotated[Path, typer.Option("--run", help="Run directory: labelled frames, checkpoint.")] = Path(
        "runs/grounding"
    ),
    out_path: Annotated[Path, typer.Option("--out", help="Where to write the heads.")] = DEFAULT_HEADS,
    config: Annotated[Path | None, typer.Option("--config", "-c", help="HeadsConfig YAML (default: shipped).")] = None,
    episodes: Annotated[int | None, typer.Option("--episodes", help="Override: train episodes per row.", min=1)] = None,
    steps: Annotated[int | None, typer.Option("--steps", help="Override: fitting steps.", min=1)] = None,
    workers: Annotated[int, typer.Option("--workers", help="Processes recording the frames.", min=1)] = 1,
    fresh: Annotated[bool, typer.Option("--fresh", help="Start over instead of resuming the run directory.")] = False,
    domain: DomainOpt = Path("domain/ember.pddl"),
    as_json: JsonOpt = False,
) -> None:
    """Fit the grounding heads on labelled frames, calibrate them on validation objects; resumes.

    The frames are scripted runs of every skill row and task start (train objects), labelled by
    the simulator's truth, standing in for frames a person labels.
    """
    import shutil
    import time

    from ember_tamp import atomic
    from ember_tamp.grounding import heads as hd
    from ember_tamp.grounding.registry import load_registry
    from ember_tamp.planning.domain import load_domain
    from sim.config import load_config

    domain_path = paths.resolve(domain)
    _require_clean(domain_path, as_json=False)
    overrides = {k: v for k, v in (("episodes", episodes), ("steps", steps)) if v is not None}
    cfg = hd.HeadsConfig.load(None if config is None else paths.resolve(config), **overrides)
    run = paths.resolve(run_dir)
    if fresh and run.exists():
        shutil.rmtree(run)
    stored = run / "heads-config.json"
    old = json.loads(stored.read_text()) if stored.exists() else None
    now = cfg.model_dump(mode="json") | {"recorder": hd.RECORDER}
    default = hd.HeadsConfig()  # a run recorded before a field existed recorded its default
    changed = [k for k in hd.FRAME_FIELDS if old is not None and old.get(k, getattr(default, k)) != now[k]]
    recorder = hd.RECORDER if old is None else old.get("recorder", 1)  # kept since version 2
    if recorder != hd.RECORDER:
        changed.append(f"recorder (version {recorder}; this code records version {hd.RECORDER})")
    if changed:
        raise BadInput(
            Problem(f"this run's frames were recorded with another {', '.join(changed)}; pass --fresh", stored)
        )
    atomic.write_text(stored, json.dumps(now, indent=1) + "\n")
    bindings = [b for b in load_registry() if not b.entry_point]  # every atom; `head: true` picks who reads
    cameras = tuple(load_config().cameras.default)
    t0 = time.time()
    for split in ("train", "val"):
        for name, frames, new in hd.collect(run, split, cfg, cameras, workers):
            if new:
                err.print(f"{split}: {name}: {frames} frames")
    net = hd.fit(
        run, bindings, cameras, cfg, progress=lambda k, loss: err.print(f"step {k}/{cfg.steps}: loss {loss:.4f}")
    )
    vobs, vlabels = hd.load_frames(run, "val", cfg)
    train_frames = hd.count_frames(run, "train", cfg)
    provenance: dict[str, Any] = {"train_frames": train_frames, "val_frames": len(vlabels)}
    if cfg.calibration == "states":
        err.print(f"calibrating on the validation objects' held-out states (seed {cfg.calibration_seed})")
        sobs, slabels = hd.held_out_states(cameras, "val", cfg.calibration_seed, cfg.calibration_trials)
        platt, provenance["calibration_f1"] = hd.calibrate(net, sobs, slabels, bindings)
        provenance["calibration_states"] = len(slabels)
        val = hd.scores(net, vobs, vlabels, bindings, platt)
    else:
        platt, val = hd.calibrate(net, vobs, vlabels, bindings)
    provenance["val_f1"] = val
    target = paths.resolve(out_path)
    hd.save(net, target, [b.atom for b in bindings], cameras, load_domain(domain_path).sha256, cfg, platt, **provenance)
    summary = {"heads": str(target), "minutes": round((time.time() - t0) / 60, 1), **provenance}
    if as_json:
        print(json.dumps(summary))
        return
    from rich.table import Table

    table = Table(title=f"grounding heads written to {target} ({train_frames} train frames)", title_justify="left")
    columns = {"F1, validation frames": val}
    if "calibration_f1" in provenance:
        columns["F1, validation states (the calibration's)"] = provenance["calibration_f1"]
    for col in ("atom", *columns):
        table.add_column(col)
    for atom in val:
        table.add_row(atom, *("—" if c[atom] is None else f"{c[atom]:.3f}" for c in columns.values()))
    out.print(table)


@bench_app.command("ground")
@handles_errors
def bench_ground(as_json: JsonOpt = False) -> None:
    """Grounding every atom of one observation, all at once against one atom at a time."""
    from ember_tamp.bench.ground import run

    report = run()
    _report(report, as_json)


@bench_app.command("sim")
@handles_errors
def bench_sim(
    steps: Annotated[int, typer.Option(help="Control steps to time per configuration.", min=10)] = 200,
    workers: Annotated[int, typer.Option(help="Worker processes for the parallel figure.", min=1)] = 2,
    as_json: JsonOpt = False,
) -> None:
    """Control steps per second: low-poly visuals against the stock Panda meshes, and with workers."""
    from ember_tamp.bench.sim import run

    report = run(steps=steps, workers=workers)
    _report(report, as_json)


@app.command()
@handles_errors
def train(
    skill: Annotated[str | None, typer.Option("--skill", "-s", help="Train one skill (skills/<name>.yaml).")] = None,
    all_skills: Annotated[bool, typer.Option("--all", help="Train every skill, in the order of skills/.")] = False,
    config: Annotated[
        Path | None, typer.Option("--config", "-c", help="LearnerConfig YAML (defaults: the paper's).")
    ] = None,
    settings: Annotated[
        list[str] | None,
        typer.Option(
            "--set",
            help="NAME=VALUE[,NAME=VALUE...]: the configuration's settings over the YAML's (draw=1 for another "
            "draw of the same recipe, max_trajectories=300); recorded in the run as the YAML's are, so "
            "resuming it asks for the same; repeatable.",
        ),
    ] = None,
    run_dir: Annotated[Path, typer.Option("--run", help="Run directory: dataset, weights, progress, log.")] = Path(
        "runs/ember"
    ),
    fresh: Annotated[bool, typer.Option("--fresh", help="Start over instead of resuming the run directory.")] = False,
    pretrained_from: Annotated[
        Path | None,
        typer.Option(
            "--pretrained-from",
            help="Start a new frozen-latent run from this run's finished pretraining (its random-action "
            "data and shared model), or from exported weights' shared model (the random-action data "
            "collected afresh); the skills' heads start fresh.",
        ),
    ] = None,
    warm_start: Annotated[
        bool,
        typer.Option(
            "--warm-start",
            help="With --pretrained-from WEIGHTS and --skill: that skill trains on from the weights' heads "
            "and the f_T its MPC rolled there, instead of fresh ones (graft it back with export --skills-from).",
        ),
    ] = False,
    dataset: Annotated[
        Path | None,
        typer.Option(
            "--dataset",
            help="Fit a comparison method's own networks (ember-no-vae), or refit EMBER (method: ember), on "
            "the dataset D this EMBER run collected, read-only, collecting nothing (the paper's protocol "
            "for its comparisons).",
        ),
    ] = None,
    objects: ObjectsOpt = "train",
    domain: DomainOpt = Path("domain/ember.pddl"),
    skills_dir: SkillsOpt = None,
    as_json: JsonOpt = False,
) -> None:
    """Algorithm 1: learn skills from the robot's own data and example images (resumes by default)."""
    import shutil

    from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn

    from ember_tamp.learning.config import LearnerConfig
    from ember_tamp.learning.offline import DatasetTrainer
    from ember_tamp.learning.trainer import Trainer, adopt_pretraining
    from ember_tamp.planning.domain import load_domain
    from ember_tamp.skillspec import find_skill, load_skills

    _check_split(objects)
    if (skill is None) == (not all_skills):
        raise BadInput(Problem("say which skills: --skill NAME or --all"))
    cfg = LearnerConfig.load(config).with_settings(settings or [])
    sources = _skills(skills_dir)
    skills = load_skills(sources)
    names = list(skills) if all_skills else [find_skill(skill or "", sources).name]
    if dataset is not None and pretrained_from is not None:
        raise BadInput(Problem("--dataset fits heads on another run's data; --pretrained-from starts a run: pick one"))
    if dataset is not None and dataset.resolve() == run_dir.resolve():
        raise BadInput(Problem("--dataset must name another run than --run (its data is read, never written)", dataset))
    if warm_start and (skill is None or pretrained_from is None or not pretrained_from.is_file()):
        raise BadInput(
            Problem(
                "--warm-start goes on with one skill from exported weights: give --skill NAME --pretrained-from WEIGHTS"
            )
        )
    if fresh and run_dir.exists():
        shutil.rmtree(run_dir)
    domain_spec = load_domain(paths.resolve(domain))
    if pretrained_from is not None and not (run_dir / "progress.json").exists():
        copied = adopt_pretraining(pretrained_from, run_dir, cfg, domain_spec, names[0] if warm_start else None)
        if pretrained_from.is_file():
            begun = f"{names[0]}'s heads and f_T" if warm_start else "the shared model"
            err.print(f"started {run_dir} on {begun} of {pretrained_from} (random-action episodes to collect)")
        else:
            err.print(f"started {run_dir} from the pretraining of {pretrained_from} ({copied} random-action episodes)")
    if dataset is not None:
        _fit_on_dataset(DatasetTrainer(cfg, run_dir, dataset, domain_spec, skills), names, as_json)
        return
    trainer = Trainer(cfg, run_dir, domain_spec, skills, split=objects)
    for problem in trainer.D.problems:
        err.print(f"[yellow]dataset:[/] {problem}")
    columns = (
        TextColumn("{task.description}"),
        BarColumn(),
        TextColumn("{task.completed}/{task.total} trajectories"),
        TextColumn("{task.fields[rates]}"),
        TimeElapsedColumn(),
    )
    try:
        with Progress(*columns, console=err) as bar:
            tasks: dict[str, Any] = {}

            def show(event: dict[str, Any]) -> None:
                show_training_event(bar, tasks, cfg, event)

            progress = trainer.train(names, on_event=show)
    finally:
        trainer.close()
    summary = {n: {k: v for k, v in progress[n].items() if k in ("trajectories", "done", "seconds")} for n in names}
    for n in names:
        recent = progress[n]["truth"][-cfg.window :]
        summary[n]["true_success_recent"] = sum(recent) / max(len(recent), 1)
    if as_json:
        print(json.dumps({"run": str(run_dir), "skills": summary}))
        return
    for n, s in summary.items():
        out.print(
            f"{n}: {s['trajectories']} trajectories, {s['seconds']:.0f} s, "
            f"ground-truth success over the last {cfg.window}: {s['true_success_recent']:.0%}"
        )


def show_training_event(bar: Any, tasks: dict[str, Any], cfg: LearnerConfig, event: dict[str, Any]) -> None:
    """One of the trainer's events on ``train``'s progress bars (a bar per phase and per skill)."""
    if event.get("phase") == "collect":  # frozen-latent: random-action data first
        name = f"random data: {event['skill']}"
        if name not in tasks:
            tasks[name] = bar.add_task(name, total=cfg.pretrain_trajectories, rates="")
        bar.update(tasks[name], completed=event["trajectory"])
        return
    if event.get("phase") == "pretrain":
        if "pretrain" not in tasks:
            tasks["pretrain"] = bar.add_task("VAE and f_T", total=event["of"], rates="")
        rates = f"VAE {event['vae']:.0f}, dynamics {event['dynamics']:.3f}"
        bar.update(tasks["pretrain"], completed=event["updates"], rates=rates)
        return
    if event.get("phase") == "pretrain-dynamics":  # cue: a fresh f_T on cached latents
        if "f_T" not in tasks:
            tasks["f_T"] = bar.add_task("f_T on cached latents", total=event["of"], rates="")
        bar.update(tasks["f_T"], completed=event["updates"], rates=f"dynamics {event['dynamics']:.3f}")
        return
    name = event["skill"]
    if name not in tasks:
        tasks[name] = bar.add_task(name, total=cfg.max_trajectories, rates="")
    rates = f"classifier {event['classifier_rate']:.0%}, ground truth {event['true_rate']:.0%}"
    bar.update(tasks[name], completed=event["trajectory"], rates=rates)


def _fit_on_dataset(trainer: DatasetTrainer, names: list[str], as_json: bool) -> None:
    """``train --dataset``: a progress bar of updates per skill, then a line (or JSON) per skill."""
    from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn

    for problem in trainer.D.problems:
        err.print(f"[yellow]dataset:[/] {problem}")
    columns = (TextColumn("{task.description}"), BarColumn(), TextColumn("{task.completed}/{task.total} updates"))
    try:
        with Progress(*columns, TimeElapsedColumn(), console=err) as bar:
            tasks: dict[str, Any] = {}

            def show(event: dict[str, Any]) -> None:
                name = "VAE on all of D" if event.get("phase") == "vae" else event["skill"]
                if name not in tasks:
                    tasks[name] = bar.add_task(name, total=event["of"])
                bar.update(tasks[name], completed=event["updates"])

            progress = trainer.train(names, on_event=show)
    finally:
        trainer.close()
    keys = ("trajectories", "updates", "done", "seconds")
    summary = {n: {k: progress[n][k] for k in keys} for n in names}
    if as_json:
        print(json.dumps({"run": str(trainer.run), "dataset": str(trainer.source), "skills": summary}))
        return
    for n, s in summary.items():
        trajectories = f"{s['trajectories']} trajectories of the dataset"
        out.print(f"{n}: {s['updates']} updates on {trajectories}, {s['seconds']:.0f} s")


@app.command()
@handles_errors
def export(
    run_dir: Annotated[
        Path,
        typer.Option(
            "--run",
            help="The training run to export, or exported weights (WEIGHTS.safetensors) to graft --skills-from into.",
        ),
    ] = Path("runs/ember"),
    out_path: Annotated[Path, typer.Option("--out", help="Where the shipped weights go.")] = DEFAULT_WEIGHTS,
    skills_from: Annotated[
        list[str] | None,
        typer.Option(
            "--skills-from",
            help="RUN:SKILL[,SKILL...]: those skills' heads, and RUN's f_T as their own, from another run begun "
            "with --pretrained-from this one (same encoder); repeatable.",
        ),
    ] = None,
    members_from: Annotated[
        list[str] | None,
        typer.Option(
            "--members-from",
            help="RUN:SKILL[,SKILL...]: those skills' heads and f_T added as ensemble members beside the skills' "
            "own (ours: the members' mean classifier and mean Eq. 5 score); RUN begun with --pretrained-from "
            "these weights; repeatable, after any --skills-from.",
        ),
    ] = None,
    classifiers_from: Annotated[
        list[str] | None,
        typer.Option(
            "--classifiers-from",
            help="SOURCE:STAGE[,STAGE...]: only those stages' success classifiers (skill/stage, or a skill for "
            "all of its stages) from SOURCE, a run or exported weights on the same encoder (ours: a skill's policy "
            "and its classifiers from two draws); repeatable, after any --skills-from.",
        ),
    ] = None,
    fp32: Annotated[bool, typer.Option("--fp32", help="Keep float32 (default: fp16).")] = False,
    domain: DomainOpt = Path("domain/ember.pddl"),
    as_json: JsonOpt = False,
) -> None:
    """Ship a run's weights: fp16, no Q target networks, the training record; skills grafted with --skills-from."""
    from ember_tamp.learning import checkpoint
    from ember_tamp.planning.domain import load_domain

    sha = load_domain(paths.resolve(domain)).sha256
    model, meta = checkpoint.load(_run_weights(run_dir), sha)
    training = _record_of(run_dir, meta)
    _warn_if_told(meta, run_dir)
    skills = dict(meta.get("skills", {}))
    for donor_dir, wanted, donor, donor_meta in _donors("--skills-from", skills_from, sha):
        model = checkpoint.graft(model, donor, wanted, Path(donor_dir))
        record = _record_of(Path(donor_dir), donor_meta)
        for name in wanted:
            skills[name] = {**donor_meta.get("skills", {}).get(name, {}), "run": donor_dir}
            training[name] = {**record.get(name, {}), "run": _run_of(record, name, donor_dir)}
    for donor_dir, wanted, donor, donor_meta in _donors("--members-from", members_from, sha):
        model = checkpoint.add_members(model, donor, wanted, Path(donor_dir))
        record = _record_of(Path(donor_dir), donor_meta)
        for name in wanted:  # the skill's record lists its members' runs and training
            mine = training.get(name, {})
            member = {**record.get(name, {}), "run": _run_of(record, name, donor_dir)}
            training[name] = {**mine, "members": [*mine.get("members", []), member]}
    for source, wanted, donor, donor_meta in _donors("--classifiers-from", classifiers_from, sha, "STAGE"):
        model = checkpoint.take_classifiers(model, donor, wanted, Path(source))
        record = _record_of(Path(source), donor_meta)
        for name in wanted:  # the skill's record names the run its classifiers were trained in
            skill, _, stage = name.partition("/")
            theirs = record.get(skill, {}).get("classifiers_from", {})
            taken = training.setdefault(skill, {}).setdefault("classifiers_from", {})
            for own in [stage] if stage else [m.partition("/")[2] for m in model.stages_of(skill)]:
                taken[own] = theirs.get(own, _run_of(record, skill, source))
    checkpoint.save(model, out_path, sha, {"skills": skills, "training": training}, not fp32, True)
    size = out_path.stat().st_size
    from ember_tamp.grounding.calibration import calibration_path

    stale = calibration_path(out_path)
    if stale.exists():  # fitted for the weights this file replaced
        stale.unlink()
        err.print(f"removed {stale}, fitted for the weights replaced; fit it again: ember-tamp calibrate -w {out_path}")
    if as_json:
        print(json.dumps({"weights": str(out_path), "bytes": size, "stages": len(model.stages)}))
        return
    out.print(f"wrote {out_path}: {size / 2**20:.1f} MiB, {len(model.stages)} stages, {'fp32' if fp32 else 'fp16'}")


def _donors(
    option: str, specs: list[str] | None, sha: str, what: str = "SKILL"
) -> Iterator[tuple[str, list[str], Any, dict[str, Any]]]:
    """Each ``RUN:SKILL[,SKILL...]`` of ``option``: the run (or weights), the names, its weights and their metadata."""
    from ember_tamp.learning import checkpoint

    for spec in specs or []:
        donor_dir, _, names = spec.rpartition(":")
        wanted = [n for n in names.split(",") if n]
        if not donor_dir or not wanted:
            raise BadInput(Problem(f"expected {option} RUN:{what}[,{what}...], got {spec!r}"))
        donor, donor_meta = checkpoint.load(_run_weights(Path(donor_dir)), sha)
        _warn_if_told(donor_meta, Path(donor_dir))
        yield donor_dir, wanted, donor, donor_meta


def _warn_if_told(meta: dict[str, Any], where: Path) -> None:
    """Say so when weights were trained with ``reward: truth``: a privileged diagnostic, not a skill to ship."""
    if meta.get("config", {}).get("reward") == "truth":
        err.print(
            f"[yellow]warning:[/] {where} was trained with `reward: truth`, the simulator's truth as its reward "
            "(a privileged diagnostic); its skills are not learned from examples and must not ship"
        )


def _run_weights(run_dir: Path) -> Path:
    """A run directory's weights; exported weights (``_is_weights``) are their own."""
    if _is_weights(run_dir):
        if not run_dir.is_file():
            raise BadInput(
                Problem(
                    "no such weights file; name a run directory or exported weights",
                    run_dir,
                    hint=nearest_file(run_dir, paths.ROOT / "weights"),
                )
            )
        return run_dir
    source = run_dir / "model.safetensors"
    if not source.exists():
        raise BadInput(Problem("no weights in this run directory; train with `ember-tamp train --all`", source))
    return source


def _is_weights(path: Path) -> bool:
    """Whether ``path`` names exported weights (a file, ``*.safetensors``) rather than a run directory."""
    return path.suffix == ".safetensors" or path.is_file()


def _record_of(source: Path, meta: dict[str, Any]) -> dict[str, Any]:
    """The training record of a run (its progress.json), or the one exported weights carry."""
    return dict(meta.get("training", {})) if _is_weights(source) else _training_record(source)


def _run_of(record: dict[str, Any], skill: str, source: str) -> str:
    """Where ``skill`` of ``source`` was trained: the run its record names (exported weights), else ``source``."""
    return str(record.get(skill, {}).get("run", source))


def _training_record(run_dir: Path) -> dict[str, Any]:
    """Per skill of a run: trajectories, seconds and whether it finished; the pretraining's totals."""
    progress_file = run_dir / "progress.json"
    record = json.loads(progress_file.read_text()) if progress_file.exists() else {}
    training: dict[str, Any] = {
        name: {"trajectories": p["trajectories"], "seconds": round(p["seconds"], 1), "done": p["done"]}
        for name, p in record.items()
        if not name.startswith("_")
    }
    if "_pretrain" in record:
        training["_pretrain"] = {k: record["_pretrain"][k] for k in ("updates", "seconds")} | {
            "trajectories": sum(record["_pretrain"]["trajectories"].values())
        }
        warm = record["_pretrain"].get("warm_start")
        if warm and warm["skill"] in training:  # trained on from exported weights: its earlier trajectories
            training[warm["skill"]]["earlier_trajectories"] = warm["trajectories"]
    return training


@app.command()
@handles_errors
def report(
    run_dir: Annotated[Path | None, typer.Option("--run", help="Training run to summarise into training.json.")] = None,
    results: Annotated[Path, typer.Option("--results", help="Folder of the results JSON and PNGs.")] = Path(
        "docs/results"
    ),
    weights: Annotated[
        Path, typer.Option("--weights", "-w", help="Shipped weights whose training record results.md lists.")
    ] = DEFAULT_WEIGHTS,
) -> None:
    """docs/results: the training record of a run, and the plots drawn from the results JSON files."""
    from ember_tamp.report import plot, write_tables, write_training

    if run_dir is not None:
        out.print(f"wrote {write_training(run_dir, results)}")
    page = results.parent / "results.md"
    if write_tables(results, page, weights):
        out.print(f"updated the tables in {page}")
    for path in plot(results):
        out.print(f"wrote {path}")


@bench_app.command("mpc")
@handles_errors
def bench_mpc(as_json: JsonOpt = False) -> None:
    """One MPC step at the paper's settings, in the fast mode and at each search the skills ask for; VAE updates/s."""
    from ember_tamp.bench.mpc import run

    report = run()
    _report(report, as_json)


def _report(report: dict[str, Any], as_json: bool) -> None:
    """A benchmark's figures: one JSON object, or one line each."""
    if as_json:
        print(json.dumps(report))
        return
    for key, value in report.items():
        out.print(f"{key:>32}: {value}")


def main() -> None:
    """Console-script entry point."""
    app()


if __name__ == "__main__":
    main()
