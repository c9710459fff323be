"""close-cabinet with its reach stage acted by one draw and its closing by another (protocol.md, measure 0).

Run from the repository root::

    python docs/results/forty-third-session/handoff.py A_WEIGHTS A_SKILLS B_WEIGHTS B_SKILLS RULE [TRIALS [START]]

RULE is truth or pixels, START home (the default) or site.

Two policies read one latent (both weights were trained --pretrained-from the shipped ones, so
their encoders agree; checked) and draw Eq. 5's candidates from one stream (so A = B is the draw's
own run, action for action): A, the reaching draw, acts while the skill is on its reach stage,
with its reach stage's heads and its own f_T; B acts on its closing (last) stage with its own.
The stage is read every frame: ``pixels``, the closing stage once A's reach classifier fires
(> 0.5), else the reach stage; ``truth``, the closing stage while the hand is within 10 cm of
the bar (privileged: the hand-over's ceiling, a diagnostic only). A_SKILLS and B_SKILLS are the
skill files each draw was trained with. Validation objects, `eval skills`' seeded starts (seed
0) from home (or, with ``site``, from where the skill's training starts leave the arm, as
``door_trace.py ... site``), the full 100 steps never stopped; per trial the steps on each policy, the first
step on B, the first frame B's last classifier fired, the door's angle (least, and at the end),
the step it first went under 1.45 rad and the simulator's verdict at step 100. The hand and the
door are read from the simulator for this report only; the policies see pixels.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import torch

from ember_tamp.evaluation import executor_seed, judge_skill, trial_seed
from ember_tamp.learning import checkpoint
from ember_tamp.learning.models import ActionSpace
from ember_tamp.learning.policy import EmberPolicy
from ember_tamp.learning.trainer import skill_config, skill_stages
from ember_tamp.planning.domain import load_domain
from ember_tamp.skillspec import load_skills
from sim import oracle, resets, samplers
from sim.scene import DeskScene

ROW = "close-cabinet"
TIPPED = 1.45  # rad: the lid falls shut from here on (forty-second session, door-tip.txt)


class Draw:
    """One draw's close-cabinet, loaded once: its weights and its skill file's stages and settings."""

    def __init__(self, weights: Path, skills: Path) -> None:
        self.model = checkpoint.load(weights)[0]
        spec = load_skills(skills)[ROW]
        self.cfg = skill_config(spec, self.model.cfg.model_copy(update={"method": "ember"}))
        self.stages = skill_stages(spec, self.cfg)

    def policy(self, seed: list[int], grip: float) -> EmberPolicy:
        """The draw's policy for one trial, seeded as `eval skills` seeds it."""
        return EmberPolicy(self.model, self.stages, self.cfg, ActionSpace(), executor_seed(seed), grip=grip)


def main(a: tuple[Path, Path], b: tuple[Path, Path], rule: str, trials: int, where: str) -> None:
    torch.set_num_threads(1)
    domain = load_domain(Path("domain/ember.pddl"))
    index = samplers.SKILL_ROWS.index(ROW)
    da, db = Draw(*a), Draw(*b)
    mine, theirs = da.model.f_enc.state_dict(), db.model.f_enc.state_dict()
    assert all(torch.allclose(v, theirs[k], atol=1e-3) for k, v in mine.items()), "two encoders"
    wins = 0
    with DeskScene(cameras=tuple(da.model.cfg.cameras)) as scene:
        for i in range(trials):
            seed = trial_seed(0, index, i, "val")
            rng = np.random.default_rng(seed)
            start = samplers.sample_skill(scene, ROW, rng, "val")
            assert start.action is not None
            if where == "site":
                oracle.run(scene, resets.approach(scene, start.action, start.targets, rng), 80)
            pa, pb = da.policy(seed, scene.gripper), db.policy(seed, scene.gripper)
            pb.generator = pa.generator  # one stream of Eq. 5's draws, as one composed skill has
            angles, on_b, fired = [scene.location_q("cabinet")], [], None
            for t in range(101):
                obs = scene.render()
                za, zb = pa.observe(obs), pb.observe(obs)
                if fired is None and pb.probs[-1] > 0.5:
                    fired = t
                if t == 100:
                    break
                if rule == "truth":
                    closing = np.linalg.norm(scene.ee_pose()[0] - oracle.handle_point(scene, "cabinet")) < 0.10
                else:
                    closing = pa.probs[0] > 0.5
                on_b.append(bool(closing))
                actor, z = (pb, zb) if closing else (pa, za)
                actor.k = len(actor.stages) - 1 if closing else 0
                action = actor.choose(z)
                pa.grip = pb.grip = float(action[4])
                scene.step(action)
                angles.append(scene.location_q("cabinet"))
            ok = judge_skill(domain, start.action, start.targets, scene)
            wins += ok
            first_b = next((t for t, x in enumerate(on_b) if x), "-")
            tipped = next((t for t, q in enumerate(angles) if q < TIPPED), "-")
            print(
                f"#{i}: {sum(on_b)} steps on B (first {first_b}), {100 - sum(on_b)} on A; B's last classifier "
                f"first fired at {fired if fired is not None else '-'}; door least {min(angles):.2f}, "
                f"{angles[-1]:.2f} at the end, under {TIPPED} at {tipped}; success {ok}",
                flush=True,
            )
    print(f"{ROW} ({where}, val, {rule}): {wins}/{trials}")


if __name__ == "__main__":
    args = sys.argv[1:]
    a, b = (Path(args[0]), Path(args[1])), (Path(args[2]), Path(args[3]))
    main(a, b, args[4], int(args[5]) if len(args) > 5 else 10, args[6] if len(args) > 6 else "home")
