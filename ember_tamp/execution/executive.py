"""The executive: Algorithm 2 of the paper, closed-loop over skills.

Ground the state from pixels, plan, run the plan's first skill until its post-condition is seen
(at most 100 steps, the paper's budget), return the arm home, ground again; replan only when the
grounded state differs from what the plan predicted; stop when the goal holds by the grounding,
or when 100 × K* steps are spent (K*: the first plan's length).

Grounding is either the learned classifiers (``classifiers``: the paper's, and the default for
learned executors) or the simulator's ground truth (``truth``: a privileged reference, for oracle
runs and tests). Either way, success at the end is judged by ground truth.

The paper's Ablation 2 is ``replan=False``: each skill of the first plan runs its full 100 steps
with no success detection, and the next follows.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from ember_tamp.errors import BadInput, EmberError, Problem, closest
from ember_tamp.evaluation import judge_goal
from ember_tamp.execution.executors import Executor, LearnedExecutor, ScriptedPrelude
from ember_tamp.planning.service import Plan, PlanningService, Step
from ember_tamp.skillspec import SkillSpec

if TYPE_CHECKING:
    from sim.scene import Snapshot

SKILL_BUDGET = 100
IDLE_ATTEMPTS = 3  # attempts that change nothing, in a row, before a run stops as stuck
# Why a skill ended when its executor has no success detection of its own (the oracle) and the
# run is grounded by a learned grounding, which judges it only after the arm's return: it ended,
# it did not fail.
SCRIPT_DONE = "its script is done; the executor has no success detection of its own, the grounding judges it"
GROUND_AT = ("home", "end", "both", "split")  # where the executive grounds after a skill (Executive's ground_at)
DEFAULT_GROUND_AT = "both"  # chosen in the thirtieth session (docs/journal.md); the paper's order is "home"


def check_ground_at(value: str | None) -> str:
    """``value`` (``DEFAULT_GROUND_AT`` for None); BadInput (exit 2, the closest named) unless in ``GROUND_AT``."""
    if value is None:
        return DEFAULT_GROUND_AT
    if value not in GROUND_AT:
        hint = closest(value, GROUND_AT)
        raise BadInput(Problem(f"unknown --ground-at {value!r}; it is one of {', '.join(GROUND_AT)}", hint=hint))
    return value


@dataclass
class SkillResult:
    """What one skill attempt did: ordinary failure is a result, not an exception."""

    step: str
    success: bool
    steps: int
    why: str
    #: The executor's script ran to its end and it sees no success of its own (a scripted
    #: executor under learned grounding): not a failure, the grounding after it judges the skill.
    ended: bool = False


@dataclass
class RunResult:
    success: bool
    believed_success: bool
    skills_executed: int
    replans: int
    steps: int
    seconds: float
    budget: int
    first_plan: list[str]
    skills: list[SkillResult] = field(default_factory=list)
    events: list[str] = field(default_factory=list)

    def to_json(self) -> dict[str, Any]:
        return {
            "success": self.success,
            "believed_success": self.believed_success,
            "skills_executed": self.skills_executed,
            "replans": self.replans,
            "steps": self.steps,
            "seconds": round(self.seconds, 2),
            "budget": self.budget,
            "first_plan": self.first_plan,
            "skills": [s.__dict__ for s in self.skills],
            "events": self.events,
        }


Observer = Callable[[dict[str, Any]], None]


class Executive:
    """Runs a goal in a scene with an executor, grounding after every skill."""

    def __init__(
        self,
        scene: Any,
        service: PlanningService,
        skills: dict[str, SkillSpec],
        executor: Executor,
        grounding: str = "classifiers",
        grounder: Any = None,
        replan: bool = True,
        perturb: str | None = None,
        seed: int = 0,
        on_record: Observer | None = None,
        on_event: Callable[[str], None] | None = None,
        ground_at: str = DEFAULT_GROUND_AT,
    ) -> None:
        """An executive for one goal in ``scene``.

        ``ground_at`` is where the state is grounded after a skill: ``home`` (the paper's way: the
        arm goes home, then the cameras are read), ``end`` (the skill's last frame, the hand
        still where it acted, then the arm goes home; a perturbation after the skill is seen only
        at the next skill's end), ``both`` (the skill's last frame and the frame at home, each
        atom read from the one where it is likelier: a hand at the cabinet sees what is in it, the
        cameras see the desk once the arm is away) or ``split`` (each atom from the frame that
        sees it: a binding with ``home: false`` from the skill's last frame, the rest at home, so a
        change during the arm's return is not hidden by a reading from before it).
        """
        if grounding not in ("classifiers", "truth"):
            raise BadInput(Problem(f"unknown grounding {grounding!r}; groundings are classifiers, truth"))
        check_ground_at(ground_at)
        if grounding == "classifiers" and grounder is None:
            raise BadInput(Problem("grounding by classifiers needs trained weights (--weights)"))
        self.scene, self.service, self.skills, self.executor = scene, service, skills, executor
        self.grounding, self.grounder, self.replan, self.perturb = grounding, grounder, replan, perturb
        self.ground_at = ground_at
        # The atoms the cameras cannot read with the arm at home (the registry's ``home: false``).
        self._unseen_from_home = [b for b in getattr(grounder, "bindings", ()) if not b.home]
        self._unseen_atoms = {b.atom for b in self._unseen_from_home}
        self.rng = np.random.default_rng([seed, 99])
        self.record = on_record or (lambda r: None)
        self._recording = on_record is not None  # the per-step record (ground truth included) costs
        self.say = on_event or (lambda s: None)
        self.by_action = {s.action: s for s in skills.values()}
        self.t = 0
        self._perturbed = False
        self.readings: dict[str, float] = {}

    # -- grounding ------------------------------------------------------------------------------

    def ground(
        self, predicted: frozenset[str], acted: frozenset[str] = frozenset(), end_frame: np.ndarray | None = None
    ) -> tuple[frozenset[str], list[str]]:
        """The believed state after a skill, and the sentences explaining any revision.

        ``acted``: the atoms the skill just run was to change; ``end_frame``: its last frame
        (``ground_at`` both or split), read beside the frame now: each atom from the likelier of
        the two (both), or from the one its binding names (split: ``home: false`` from the end).
        """
        from sim import truth

        if self.grounding == "truth":
            return truth.ground_truth(self.scene), []
        from ember_tamp.grounding.belief import revise

        frames = [self.scene.render()] + ([] if end_frame is None else [end_frame])
        per_frame = zip(*self.grounder.read(np.stack(frames)), strict=True)
        if self.ground_at == "split" and end_frame is not None:
            readings = [end if home.atom in self._unseen_atoms else home for home, end in per_frame]
        else:
            readings = [max(each, key=lambda r: r.p) for each in per_frame]
        self.readings = {r.atom: r.p for r in readings}
        verdicts = {r.atom: r.holds for r in readings}
        at_end = self.ground_at == "end" or end_frame is not None
        for b in self._unseen_from_home:
            # An atom the cameras cannot read from home: "it does not hold" counts only on the last
            # frame of the skill that changed it; anywhere else the belief keeps what it had.
            if verdicts.get(b.atom) is False and not (at_end and any(map(b.matches, acted))):
                verdicts[b.atom] = None
        return revise(predicted, verdicts)

    def _effects_seen(self, step: Step) -> bool:
        """Whether the grounding sees the step's effects (its post-condition) now."""
        from ember_tamp.evaluation import judge_skill

        targets = [a for a in step.args if a != "robot"] or [""]
        if self.grounding == "truth":
            return judge_skill(self.service.domain, step.action, targets, self.scene)
        return self.executor.believes_done()

    def _effects_reader(self, step: Step) -> Callable[[np.ndarray], float] | None:
        """How the grounding reads the step's effects from an observation (``mpc.stop_by: grounding``)."""
        from ember_tamp.grounding.grounder import effects_reader

        if self.grounding != "classifiers" or self.grounder is None:
            return None
        return effects_reader(self.grounder, self.service.domain.actions[step.action])

    # -- one skill ------------------------------------------------------------------------------

    def _act(self, action: np.ndarray, skill: str, stage: str | None) -> None:
        from sim import truth

        t0 = time.perf_counter()
        self.scene.step(action)
        self.t += 1
        if not self._recording:
            return
        self.record(
            {
                "kind": "step",
                "t": self.t,
                "skill": skill,
                "stage": stage,
                "action": [float(x) for x in action],
                "p": {k: round(v, 4) for k, v in self.readings.items()},
                "truth": sorted(truth.ground_truth(self.scene)),
                "ms": round((time.perf_counter() - t0) * 1000, 2),
            }
        )

    def _diverged(self) -> str | None:
        """Why the world left what the robot can recover from, if it did (an item fell off, NaN)."""
        from sim import truth

        for name, item in self.scene.items.items():
            pos, _ = self.scene.pose(item.body)
            if not np.all(np.isfinite(pos)):
                return f"{name}'s pose is not finite"
            if truth.fallen(self.scene, name):
                return f"{name} fell off the desk"
        return None

    def run_skill(self, step: Step, budget: int, detect: bool = True) -> SkillResult:
        """Run one step of the plan for at most ``budget`` control steps."""
        spec = self.by_action.get(step.action)
        if spec is None:
            raise BadInput(Problem(f"no skill executes action {step.action}: add skills/{step.action}.yaml"))
        snapshot = self.scene.snapshot()
        self.record({"kind": "event", "t": self.t, "what": "snapshot"})
        try:
            return self._run_skill(step, spec, budget, detect, snapshot)
        finally:
            self.scene.forget(snapshot)  # a saved physics state holds memory until removed

    def _run_skill(self, step: Step, spec: SkillSpec, budget: int, detect: bool, snapshot: Snapshot) -> SkillResult:
        used = 0
        if spec.prelude is not None:  # a scripted skill of its own, run first with its own budget
            prelude = ScriptedPrelude(spec.prelude)
            prelude.begin(step, spec, self.scene)
            for _ in range(SKILL_BUDGET):
                if (a := prelude.act(self.scene.render())) is None:
                    break
                self._act(a, f"{spec.prelude} (scripted)", None)
        self.executor.robot_gripper(self.scene.gripper)  # the robot's own last command, not the world
        self.executor.effects_reader(self._effects_reader(step))
        self.executor.begin(step, spec, self.scene if self.executor.privileged else None)
        why, ended = "ran out of its step budget", False
        while used < budget:
            obs = self.scene.render()
            action = self.executor.act(obs)
            if detect and self._effects_seen(step):
                return SkillResult(str(step), True, used, "its post-condition is seen")
            if action is None:
                if detect:
                    ended = self.grounding != "truth" and not self.executor.detects_success
                    why = SCRIPT_DONE if ended else "the executor stopped before its post-condition was seen"
                    break
                action = np.zeros(5)
                action[4] = self.scene.gripper
            stage = self.executor.stage if isinstance(self.executor, LearnedExecutor) else None
            self._act(action, str(step), stage)
            used += 1
            diverged = self._diverged()
            if diverged is not None:
                self.scene.restore(snapshot)
                self.record({"kind": "event", "t": self.t, "what": "restore"})
                self.say(f"the world diverged ({diverged}): restored the state before {step}")
                return SkillResult(str(step), False, used, f"the world diverged: {diverged}; restored")
        success = self._effects_seen(step) if detect else False
        why = "its post-condition is seen" if success else why
        return SkillResult(str(step), success, used, why, ended=ended and not success)

    def arm_reset(self) -> None:
        """The arm back home after a skill (a scripted motion, as on the paper's robot)."""
        from sim import oracle

        for a in oracle.arm_reset(self.scene):
            self._act(a, "arm-reset", None)

    def _maybe_perturb(self, step: Step) -> None:
        from sim import perturb

        if self.perturb is None or self._perturbed:
            return
        trigger = {"drop": "grasp-", "close": "open-", "move": "place-"}[self.perturb]
        if step.action.startswith(trigger):
            said = perturb.perturb(self.scene, self.perturb, self.rng)
            if said is not None:
                self._perturbed = True
                self.record({"kind": "event", "t": self.t, "what": "perturb", "perturb": self.perturb})
                for _ in range(15):  # let it fall, as the world would
                    self._act(np.array([0, 0, 0, 0, self.scene.gripper], float), "perturbation", None)
                self.say(f"perturbation: {said}")

    # -- Algorithm 2 ----------------------------------------------------------------------------

    def run(self) -> RunResult:
        """Run the goal to the end; judge it by ground truth."""
        t0 = time.perf_counter()
        believed, _ = self.ground(self.service.initial_state)
        try:
            plan = self.service.plan(believed)
        except EmberError as e:
            self.say(f"no plan from the grounded start: {e}")
            return RunResult(False, False, 0, 0, 0, time.perf_counter() - t0, 0, [], events=[str(e)])
        budget = SKILL_BUDGET * max(plan.length, 1)
        result = RunResult(False, False, 0, 0, 0, 0.0, budget, [str(s) for s in plan.steps])
        self.say("plan: " + " ".join(str(s) for s in plan.steps) if plan.steps else "the goal already holds")
        if not self.replan:
            believed = self._run_open_loop(plan, result)
        else:
            believed = self._run_closed_loop(plan, believed, budget, result)
        final, _ = self.ground(believed)  # from the belief the run ended with, not the one it began with
        result.believed_success = self.service.satisfies_goal(final)
        result.success, left_ajar = judge_goal(self.service.problem.goal, self.scene)
        if left_ajar:
            result.events.append("left ajar: " + ", ".join(left_ajar))
        result.seconds = time.perf_counter() - t0
        return result

    @staticmethod
    def _skill_steps(result: RunResult) -> int:
        """The skills' control steps: what a run reports."""
        return sum(s.steps for s in result.skills)

    @staticmethod
    def _charged_steps(result: RunResult) -> int:
        """The task's clock: the skills' control steps, and at least one for every attempt.

        An attempt that ends before it acts (the executor gives up at once, or its detector
        sees the post-condition that the grounding then does not) would otherwise cost
        nothing, and replanning the same step would repeat it forever.
        """
        return sum(max(s.steps, 1) for s in result.skills)

    def _run_open_loop(self, plan: Plan, result: RunResult) -> frozenset[str]:
        """The plan run through once, no grounding between its skills; the state it predicts at its end."""
        for step in plan.steps:
            r = self.run_skill(step, SKILL_BUDGET, detect=False)
            result.skills.append(r)
            result.skills_executed += 1
            self.say(f"{step}: ran {r.steps} steps (no success detection)")
            self.arm_reset()
            self._maybe_perturb(step)
        result.steps = self._skill_steps(result)
        return plan.states[-1]

    def _run_closed_loop(self, plan: Plan, believed: frozenset[str], budget: int, result: RunResult) -> frozenset[str]:
        """Algorithm 2's loop until the goal is believed reached, the budget spent or no plan; the belief at its end."""
        i, idle = 0, 0
        while not self.service.satisfies_goal(believed):
            spent = self._charged_steps(result)
            if spent >= budget:
                self.say(f"out of the task's budget of {budget} steps")
                break
            if i >= plan.length:  # the plan ran out but the goal is not seen: plan again
                plan, i = self._replan(believed, result, "the plan is done but the goal is not seen")
                if plan is None:
                    break
                continue
            step = plan.steps[i]
            t0, before, perturbed = self.t, believed, self._perturbed
            r = self.run_skill(step, min(SKILL_BUDGET, budget - spent))
            acted_at_all = self.t > t0  # a step of the skill or of its scripted prelude
            result.skills.append(r)
            result.skills_executed += 1
            verdict = "succeeded" if r.success else "ended" if r.ended else "failed"
            self.say(f"{step}: {verdict} in {r.steps} steps ({r.why})")
            predicted = plan.states[i + 1]
            acted = predicted ^ plan.states[i]
            end_frame = None
            if self.ground_at == "end":
                believed, notes = self.ground(predicted, acted)
            elif self.ground_at in ("both", "split") and self.grounding == "classifiers":
                end_frame = self.scene.render()
            self.arm_reset()
            self._maybe_perturb(step)
            if self.ground_at != "end":
                believed, notes = self.ground(predicted, acted, end_frame)
            for note in notes:
                self.say(f"belief: {note}")
            # The skill took no step (the arm's return from home to home moves nothing), no
            # perturbation came and the belief is the one it had: the world and what is believed of
            # it are as before, so the same plan would run the same attempt again, without end.
            unchanged = not acted_at_all and self._perturbed == perturbed and believed == before
            idle = idle + 1 if unchanged else 0
            if idle >= IDLE_ATTEMPTS:
                why = f"stuck: {step} ended without acting {idle} times running, the belief unchanged"
                self.say(why)
                result.events.append(why)
                break
            if believed == predicted and r.success:
                i += 1
                continue
            if believed == predicted:  # nothing looks different, but the skill did not see success
                plan, i = self._replan(believed, result, f"{step} did not see its post-condition ({r.why})")
                if plan is None:
                    break
                continue
            missing = sorted(predicted - believed)
            extra = sorted(believed - predicted)
            why = "the grounded state differs from the plan's prediction: " + ", ".join(
                [*(f"expected {a}" for a in missing), *(f"unexpected {a}" for a in extra)]
            )
            plan, i = self._replan(believed, result, why)
            if plan is None:
                break
        result.steps = self._skill_steps(result)
        if self.service.satisfies_goal(believed):  # the one exit no other line records
            result.events.append(f"believed the goal reached after {result.steps} steps")
        return believed

    def _replan(self, believed: frozenset[str], result: RunResult, why: str) -> tuple[Any, int]:
        result.replans += 1
        self.say(f"replan: {why}")
        self.record({"kind": "event", "t": self.t, "what": "replan", "why": why})
        try:
            plan = self.service.plan(believed)
        except EmberError as e:
            self.say(f"the planner gives up: {e}")
            result.events.append(str(e))
            return None, 0
        self.say("plan: " + " ".join(str(s) for s in plan.steps))
        return plan, 0


def replay(trace: Path) -> list[tuple[int, bool]]:
    """Re-run a trace's recorded actions from its seeded start; (t, same ground truth) per step."""
    import json

    from ember_tamp import paths
    from ember_tamp.planning.domain import load_domain
    from ember_tamp.planning.lint import load_problem
    from sim import samplers, truth
    from sim.scene import DeskScene

    lines = [json.loads(line) for line in trace.read_text().splitlines() if line.strip()]
    header = lines[0]
    domain = load_domain(paths.resolve(Path(header["domain"])))
    problem = load_problem(paths.resolve(Path(header["goal"])), domain)
    out: list[tuple[int, bool]] = []
    with DeskScene(cameras=tuple(header["cameras"])) as scene:
        types = {o: t for o, t in problem.objects.items() if t in ("item", "marker")}
        samplers.sample_init(scene, problem.init, types, np.random.default_rng(header["seed"]), header["objects"])
        snapshots: list[Any] = []
        rng = np.random.default_rng([header["seed"], 99])
        from sim import perturb

        for rec in lines[1:]:
            if rec["kind"] == "event":
                if rec["what"] == "snapshot":
                    if snapshots:
                        scene.forget(snapshots.pop())
                    snapshots.append(scene.snapshot())
                elif rec["what"] == "restore":
                    scene.restore(snapshots[-1])
                elif rec["what"] == "perturb":
                    perturb.perturb(scene, rec["perturb"], rng)
            elif rec["kind"] == "step":
                scene.step(rec["action"])
                out.append((rec["t"], sorted(truth.ground_truth(scene)) == rec["truth"]))
    return out
