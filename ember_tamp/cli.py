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
import traceback
from collections.abc import Callable
from pathlib import Path
from typing import Annotated, Any, TypeVar

import typer
from rich.console import Console

from ember_tamp import paths
from ember_tamp.errors import BadInput, EmberError, ExitCode, Unsolvable

app = typer.Typer(
    name="ember-tamp",
    help="EMBER: example-driven model-based RL skills, sequenced by a STRIPS planner.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)
bench_app = typer.Typer(help="Benchmarks: each measures a naive baseline in the same run.", no_args_is_help=True)
app.add_typer(bench_app, name="bench")

out = Console(highlight=False)
err = Console(stderr=True, highlight=False)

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
    if as_json:
        print(json.dumps(report))
        return
    for key, value in report.items():
        out.print(f"{key:>28}: {value}")


def main() -> None:
    """Console-script entry point."""
    app()


if __name__ == "__main__":
    main()
