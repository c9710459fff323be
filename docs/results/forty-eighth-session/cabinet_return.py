"""How many pixels show an item placed in the cabinet during a task, at the place's end and on the arm's way home.

python docs/results/forty-eighth-session/cabinet_return.py TRIALS SPLIT truth|shipped [HEADS ...]

Table 2's organize-desk starts (seed 0, trials 0..TRIALS-1, as `eval tasks` draws them), run by
the executive with the oracle's skills, grounded by the truth (`oracle`: a skill stops as soon as
the truth sees its effects) or by the shipped grounding (`oracle-grounded`: the oracle's script
runs to its end, as it cannot see its own success). After every `place-in-cabinet`
that left its item in the cabinet, the item's pixels in each camera (PyBullet's segmentation
mask: privileged, a measure of the scene, not of a model) on the place's last frame (what
`ground_at: both` reads `(at ? cabinet)` from) and after each step of the arm's scripted return;
and, per place, each HEADS file's reading of `(at ? cabinet)` on that last frame beside the wrist
camera's pixels of the item.
"""

import sys
from pathlib import Path

import numpy as np

from ember_tamp.execution.executive import Executive
from ember_tamp.execution.executors import OracleExecutor
from ember_tamp.execution.tasks import draw_start
from ember_tamp.grounding import heads as hd
from ember_tamp.grounding.grounder import Grounder
from ember_tamp.grounding.registry import GROUNDING_YAML, load_registry
from ember_tamp.planning.service import PlanningService
from ember_tamp.skillspec import load_skills
from sim import oracle, truth
from sim.scene import DeskScene

sys.path.insert(0, str(Path(__file__).parent.parent))
from object_pixels import CAMERAS, bodies_seen

SEED = 0


def pixels(scene: DeskScene, body: int) -> dict[str, int]:
    return {name: int((bodies_seen(scene, name) == body).sum()) for name in CAMERAS}


class Watched(Executive):
    """The executive, counting the placed item's pixels through each return from the cabinet."""

    placed: str | None = None
    returns: list[list[dict[str, int]]]
    ends: list[np.ndarray]

    def run_skill(self, step, budget, detect=True):  # type: ignore[no-untyped-def]
        result = super().run_skill(step, budget, detect)
        self.placed = step.args[-1] if step.action == "place-in-cabinet" else None
        return result

    def arm_reset(self) -> None:
        item = self.placed
        if item is None or f"(at {item} cabinet)" not in truth.ground_truth(self.scene):
            super().arm_reset()
            return
        body = self.scene.items[item].body
        self.ends.append(self.scene.render())  # the observed cameras' last frame of the place
        seen = [pixels(self.scene, body)]
        for a in oracle.arm_reset(self.scene):
            self._act(a, "arm-reset", None)
            seen.append(pixels(self.scene, body))
        self.returns.append(seen)


def main(trials: int, split: str, grounding: str, heads_files: list[str]) -> None:
    goal = Path("goals/organize-desk.pddl")
    service = PlanningService(Path("domain/ember.pddl"), goal)
    skills, returns, ends = load_skills(), [], []
    observed = ("wrist", "left-shoulder", "right-shoulder", "left-waist")  # what the skills and heads see
    for trial in range(trials):
        with DeskScene(cameras=observed) as scene:
            draw_start(scene, service, goal.stem, SEED, trial, split)
            grounder = None
            if grounding == "shipped":
                weights, heads = Path("weights/ember.safetensors"), Path("weights/grounding.safetensors")
                grounder = Grounder.from_checkpoint(
                    weights, service.domain.sha256, load_registry(GROUNDING_YAML), heads=heads
                )
            executive = Watched(
                scene,
                service,
                skills,
                OracleExecutor(),
                grounding="truth" if grounder is None else "classifiers",
                grounder=grounder,
                seed=SEED + trial,
            )
            executive.returns, executive.ends = [], []
            executive.run()
            returns += executive.returns
            ends += executive.ends
    print(
        f"{len(returns)} places in the cabinet over {trials} organize-desk trials ({split}, grounded by {grounding});"
    )
    print("median (min-max) pixels of the item")
    longest = max(len(r) for r in returns)
    print("| frame | " + " | ".join(f"`{c}`" for c in CAMERAS) + " |")
    print("|---" * (1 + len(CAMERAS)) + "|")
    for k in range(longest):
        at = [r[k] for r in returns if len(r) > k]
        cells = []
        for c in CAMERAS:
            v = [p[c] for p in at]
            cells.append(f"{np.median(v):.0f} ({min(v)}-{max(v)})")
        label = "the place's last frame" if k == 0 else f"return step {k} ({len(at)} returns)"
        print(f"| {label} | " + " | ".join(cells) + " |")
    if not heads_files:
        return
    wrist = np.array([r[0]["wrist"] for r in returns])
    read = {}
    for path in heads_files:
        heads = hd.load(Path(path), observed, ["(at ? cabinet)"])
        read[Path(path).name] = 1 / (1 + np.exp(-heads.logits(np.stack(ends))["(at ? cabinet)"]))
    print(
        "\n`(at ? cabinet)` on each place's last frame: places read there (p > 0.5), "
        "by the wrist camera's pixels of the item"
    )
    print("| the item's wrist pixels | places | " + " | ".join(f"`{n}`" for n in read) + " |")
    print("|---|---|" + "---|" * len(read))
    for lo, hi in ((0, 0), (1, 19), (20, 49), (50, 10**6)):
        m = (wrist >= lo) & (wrist <= hi)
        band = f"{lo}" if lo == hi else (f"{lo}-{hi}" if hi < 10**6 else f"{lo} or more")
        print(f"| {band} | {int(m.sum())} | " + " | ".join(f"{int((p[m] > 0.5).sum())}" for p in read.values()) + " |")


if __name__ == "__main__":
    main(int(sys.argv[1]), sys.argv[2], sys.argv[3], sys.argv[4:])
