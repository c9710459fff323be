"""For Table 2 trials of oracle-grounded: where the belief first parts from the truth (JSONL out)."""
import json, sys, zlib
from pathlib import Path
import numpy as np
from ember_tamp.execution.executive import Executive
from ember_tamp.execution.tasks import _executor
from ember_tamp.planning.service import PlanningService
from ember_tamp.grounding.grounder import Grounder
from ember_tamp.grounding.registry import GROUNDING_YAML, load_registry
from ember_tamp.skillspec import load_skills
from sim import samplers, truth
from sim.scene import DeskScene

out = open(sys.argv[1], "a")
heads = Path(sys.argv[2])
jobs = [(a.split(":")[0], int(a.split(":")[1])) for a in sys.argv[3:]]
skills = load_skills()
rel = lambda s: {a for a in s if not a.startswith("(at robot")}
for goal_name, i in jobs:
    goal = Path(f"goals/{goal_name}.pddl"); seed = 0
    service = PlanningService(Path("domain/ember.pddl"), goal)
    grounder = Grounder.from_checkpoint(Path("weights/ember.safetensors"), service.domain.sha256, load_registry(GROUNDING_YAML), heads=heads)
    misses, last = [], {"skill": None}
    orig_run_skill = Executive.run_skill
    def run_skill(self, step, budget, detect=True):
        last["skill"] = str(step)
        return orig_run_skill(self, step, budget, detect)
    orig = Executive.ground
    def ground(self, predicted, acted=frozenset(), end_frame=None):
        b, why = orig(self, predicted, acted, end_frame)
        t = truth.ground_truth(self.scene)
        wb, mt = sorted(rel(b) - t), sorted(rel(t) - b)
        if (wb or mt) and len(misses) < 3:
            frames = [self.scene.render()] + ([] if end_frame is None else [end_frame])
            rs = self.grounder.read(np.stack(frames))
            misses.append({"t": self.t, "after": last["skill"], "believed_not_true": wb, "true_not_believed": mt,
                           "truth": sorted(rel(t)), "why": why,
                           "p": {r.atom: [round(x[k].p, 3) for x in rs] for k, r in enumerate(rs[0])}})
        return b, why
    Executive.ground, Executive.run_skill = ground, run_skill
    g = zlib.crc32(goal.stem.encode())
    types = {o: t for o, t in service.problem.objects.items() if t in ("item", "marker")}
    with DeskScene(cameras=grounder.cameras) as scene:
        samplers.sample_init(scene, service.problem.init, types, np.random.default_rng([seed, g, i]), "test")
        e = Executive(scene, service, skills, _executor("oracle", service.domain.sha256, seed + i, grounder.model),
                      grounding="classifiers", grounder=grounder, replan=True, seed=seed + i, ground_at="both")
        r = e.run()
    Executive.ground, Executive.run_skill = orig, orig_run_skill
    out.write(json.dumps({"goal": goal_name, "trial": i, "success": r.success, "believed": r.believed_success,
                          "events": r.events, "misses": misses}) + "\n"); out.flush()
