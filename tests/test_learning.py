"""The EMBER learner: losses, Q-learning, MPC, Algorithm 1 end to end, resume, pixels only."""

from __future__ import annotations

import copy
import functools
import json
import shutil
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import torch
from catalog import DOMAIN
from pydantic import ValidationError
from safetensors.torch import load_file

from ember_tamp.errors import BadInput
from ember_tamp.learning import checkpoint, losses
from ember_tamp.learning import trainer as trainer_module
from ember_tamp.learning.config import LearnerConfig, MPCConfig
from ember_tamp.learning.dataset import Episode, EpisodeStore
from ember_tamp.learning.models import ActionSpace, EmberModel, to_input
from ember_tamp.learning.mpc import select_action
from ember_tamp.learning.policy import EmberPolicy
from ember_tamp.learning.trainer import Trainer, skill_config
from ember_tamp.planning.domain import load_domain
from ember_tamp.skillspec import find_skill

TINY = LearnerConfig(
    cameras=("wrist", "left-shoulder"),
    z_dim=8,
    channels=(8, 16, 16, 16),
    hidden=32,
    head_layers=3,
    H_train=6,
    J=2,
    batch_size=4,
    mpc=MPCConfig(m0=6, m1=6, L=2),
    min_trajectories=2,
    window=2,
    max_trajectories=3,
)
SPACE = ActionSpace()


def test_paper_defaults() -> None:
    cfg = LearnerConfig()
    assert (cfg.mpc.m0, cfg.mpc.m1, cfg.mpc.L, cfg.gamma, cfg.H_train, cfg.H_test, cfg.head_layers) == (
        150,
        200,
        5,
        0.98,
        50,
        100,
        5,
    )
    assert len(cfg.cameras) == 4


def test_bad_config_is_bad_input(tmp_path: Path) -> None:
    path = tmp_path / "c.yaml"
    path.write_text("method: emberr\n")
    with pytest.raises(BadInput, match="did you mean 'ember'"):
        LearnerConfig.load(path)
    path.write_text("mpc: {m0: -1}\n")
    with pytest.raises(BadInput, match=r"mpc\.m0"):
        LearnerConfig.load(path)
    path.write_text("skill_negatives: 0.5\n")
    with pytest.raises(BadInput, match="needs schedule: frozen-latent"):
        LearnerConfig.load(path)


def _toy_batch(b: int = 8) -> tuple[torch.Tensor, torch.Tensor]:
    g = torch.Generator().manual_seed(0)
    obs = torch.randint(0, 255, (b, TINY.mpc.L + 1, 2, 64, 64, 3), generator=g, dtype=torch.uint8)
    return obs, SPACE.normalize(SPACE.sample(b * TINY.mpc.L, g)).view(b, TINY.mpc.L, 5)


def test_foreground_weighs_only_the_pixels_that_differ_from_the_batchs_median() -> None:
    """``recon_foreground``: a pixel that moves counts 1 + w times; the static scene counts once."""
    from types import SimpleNamespace

    model = SimpleNamespace(  # an exact encoder (z = mu = 0) and a decoder that draws grey
        f_enc=lambda x: (torch.zeros(len(x), TINY.z_dim), torch.full((len(x), TINY.z_dim), -80.0)),
        f_dec=lambda z: torch.full((len(z), 6, 64, 64), 0.5),
    )
    x = torch.full((4, 6, 64, 64), 0.5)
    x[0, 3:6, 10, 10] = 1.0  # one pixel of the second camera, in one frame: it moves
    x[:, 0:3, 5, 5] = 0.0  # a pixel that is dark in every frame: the static scene, however wrong
    plain, weighted = losses.vae_loss(model, x), losses.vae_loss(model, x, foreground=9.0)  # type: ignore[arg-type]
    static = 3 * 0.25  # the dark pixel's error, in every frame
    assert float(plain["recon"]) == pytest.approx(static + 3 * 0.25 / 4)
    assert float(weighted["recon"]) == pytest.approx(static + 10 * 3 * 0.25 / 4)


def test_every_loss_decreases_on_a_toy_batch() -> None:
    torch.manual_seed(0)
    model = EmberModel(TINY)
    model.add_stage("s/a")
    opt = torch.optim.Adam(model.parameters(), lr=1e-3)
    obs, a = _toy_batch()
    pos = torch.randint(0, 255, (8, 2, 64, 64, 3), dtype=torch.uint8)
    first: dict[str, float] = {}
    last: dict[str, float] = {}
    for step in range(60):
        vd = losses.vae_dynamics_loss(model, obs, a, 1.0)
        z = vd["mu"]
        cls = losses.classifier_loss(model, "s/a", model.encode(pos), z.reshape(-1, TINY.z_dim))
        y = torch.zeros(8 * TINY.mpc.L)
        q = losses.q_loss(model, "s/a", z[:, :-1].reshape(-1, TINY.z_dim), a.reshape(-1, 5), y + 0.5)
        total = vd["vae"] + vd["dynamics"] + cls + q
        opt.zero_grad()
        total.backward()
        opt.step()
        now = {
            k: float(v.detach())
            for k, v in {"vae": vd["vae"], "dynamics": vd["dynamics"], "classifier": cls, "q": q}.items()
        }
        if step == 0:
            first = now
        last = now
    for k in first:
        assert last[k] < first[k], (k, first[k], last[k])


def test_q_learning_solves_a_latent_toy_problem() -> None:
    """A 1-D corridor in the latent: success at z0 > 0.5; actions' dx move z0. Q must prefer +dx."""
    torch.manual_seed(0)
    cfg = TINY.model_copy(update={"z_dim": 2})
    model = EmberModel(cfg)
    stage = "toy/goal"
    model.add_stage(stage)
    with torch.no_grad():  # a classifier that knows the goal: f_R(z) = 20 (z0 - 0.5)
        head = model.R(stage).net
        for layer in head:
            if isinstance(layer, torch.nn.Linear):
                layer.weight.zero_()
                layer.bias.zero_()
        head[0].weight[0, 0] = 1.0
        head[2].weight[0, 0] = 1.0
        head[-1].weight[0, 0] = 20.0
        head[-1].bias[0] = -10.0
    g = torch.Generator().manual_seed(1)
    opt = torch.optim.Adam(model.Q(stage).parameters(), lr=3e-3)
    for _ in range(600):
        z = torch.rand(128, 2) * 2 - 1
        a_real = SPACE.sample(128, g)
        a = SPACE.normalize(a_real)
        z_next = z.clone()
        z_next[:, 0] = (z[:, 0] + a_real[:, 0] / 40).clamp(-1, 1)
        y = losses.q_target(model, stage, z_next, SPACE, 16, 0.9, g)
        loss = losses.q_loss(model, stage, z, a, y)
        opt.zero_grad()
        loss.backward()
        opt.step()
        model.update_targets(0.05)
    z = torch.tensor([[0.3, 0.0]]).expand(2, 2)
    forward = SPACE.normalize(torch.tensor([[4.0, 0, 0, 0, 0], [-4.0, 0, 0, 0, 0]]))
    q = model.Q(stage)(z, forward)
    assert q[0] > q[1] + 0.05


def test_mpc_picks_the_better_action() -> None:
    """f_T moves z by the action's dx; Q rewards large z0: Eq. 5 must choose dx > 0."""
    cfg = TINY.model_copy(update={"z_dim": 2, "mpc": MPCConfig(m0=64, m1=4, L=2)})
    model = EmberModel(cfg)
    stage = "toy/goal"
    model.add_stage(stage)

    class Shift(torch.nn.Module):
        def forward(self, x: torch.Tensor) -> torch.Tensor:
            out = torch.zeros(len(x), 2)
            out[:, 0] = x[:, 2]  # the normalised dx
            return out

    class Value(torch.nn.Module):
        def forward(self, x: torch.Tensor) -> torch.Tensor:
            return x[..., :1]

    model.f_T.net = Shift()  # type: ignore[assignment]
    model.Q(stage).net = Value()  # type: ignore[assignment]
    model.V(stage).net = Value()  # type: ignore[assignment]
    for fast in (False, True):
        mpc = cfg.mpc.model_copy(update={"fast": fast})
        picks = [
            float(
                select_action(model, torch.zeros(1, 2), stage, mpc, SPACE, generator=torch.Generator().manual_seed(i))[
                    0
                ]
            )
            for i in range(10)
        ]
        assert min(picks) > 0
    bee = [
        float(
            select_action(model, torch.zeros(1, 2), stage, cfg.mpc, SPACE, "bee", torch.Generator().manual_seed(i))[0]
        )
        for i in range(3)
    ]
    assert len(bee) == 3


def _examples(tmp_path: Path, skill: str) -> object:
    from sim.examples import generate
    from sim.scene import DeskScene

    spec = find_skill(skill).model_copy(update={"examples": str(tmp_path / "examples")})
    with DeskScene(cameras=TINY.cameras) as scene:
        generate(spec, 3, scene)
    return spec


class Stop(Exception):
    """An interruption, as a crash or Ctrl-C would make one."""


def stop_after_the_first_trajectory(event: dict[str, object]) -> None:
    """A training observer that interrupts once a skill's first trajectory is in (not pretraining)."""
    if event.get("trajectory") == 1 and "phase" not in event:
        raise Stop


def test_algorithm_1_end_to_end_and_resume(tmp_path: Path) -> None:
    spec = _examples(tmp_path, "close-right-drawer")
    domain = load_domain(DOMAIN)
    run = tmp_path / "run"
    trainer = Trainer(TINY, run, domain, {spec.name: spec})  # type: ignore[attr-defined, dict-item]

    with pytest.raises(Stop):
        trainer.train([spec.name], on_event=stop_after_the_first_trajectory)  # type: ignore[attr-defined]
    trainer.close()
    progress = json.loads((run / "progress.json").read_text())
    assert progress["close-right-drawer"]["trajectories"] == 1
    # A crash mid-episode leaves a half-written directory: detected, removed, never loaded.
    (run / "data" / ".000001.tmp").mkdir()
    resumed = Trainer(TINY, run, domain, {spec.name: spec})  # type: ignore[attr-defined, dict-item]
    assert len(resumed.D) == 1 and any("half-written" in p for p in resumed.D.problems)
    resumed.train([spec.name])  # type: ignore[attr-defined]
    resumed.close()
    state = json.loads((run / "progress.json").read_text())["close-right-drawer"]
    assert state["trajectories"] >= 2 and state["done"]
    assert len(EpisodeStore(run / "data")) == state["trajectories"]
    _, meta = checkpoint.load(run / "model.safetensors", domain.sha256, TINY.cameras)
    assert set(meta["stages"]) == {"close-right-drawer/closed"}
    lines = (run / "metrics.jsonl").read_text().splitlines()
    assert {"classifier_rate", "true_rate", "vae", "q"} <= set(json.loads(lines[-1]))


@pytest.mark.parametrize(
    "cfg",
    [TINY, TINY.model_copy(update={"schedule": "frozen-latent", "pretrain_trajectories": 1, "pretrain_updates": 2})],
    ids=["joint", "frozen-latent"],
)
def test_an_interrupted_run_ends_as_an_unbroken_one_would(tmp_path: Path, cfg: LearnerConfig) -> None:
    """Stopped after its first trajectory and resumed, a run ends with the weights of one never stopped."""
    spec: Any = _examples(tmp_path, "close-right-drawer")
    domain = load_domain(DOMAIN)
    cfg = cfg.model_copy(update={"max_trajectories": 2, "reset_start": 0.5})
    skills = {spec.name: spec}
    unbroken = Trainer(cfg, tmp_path / "unbroken", domain, skills)
    unbroken.train([spec.name])
    unbroken.close()
    stopped = Trainer(cfg, tmp_path / "stopped", domain, skills)
    with pytest.raises(Stop):
        stopped.train([spec.name], on_event=stop_after_the_first_trajectory)
    stopped.close()
    resumed = Trainer(cfg, tmp_path / "stopped", domain, skills)
    resumed.train([spec.name])
    resumed.close()
    a = load_file(tmp_path / "unbroken" / "model.safetensors")
    b = load_file(tmp_path / "stopped" / "model.safetensors")
    assert a.keys() == b.keys()
    assert all(torch.equal(a[k], b[k]) for k in a), [k for k in a if not torch.equal(a[k], b[k])][:5]


def test_checkpoint_mismatch_is_refused(tmp_path: Path) -> None:
    model = EmberModel(TINY)
    model.add_stage("open-cabinet/opened")
    path = tmp_path / "m.safetensors"
    checkpoint.save(model, path, "a" * 64)
    loaded, _ = checkpoint.load(path, "a" * 64, TINY.cameras)
    assert loaded.stages == ["open-cabinet/opened"]
    with pytest.raises(BadInput, match="another version of the domain"):
        checkpoint.load(path, "b" * 64)
    with pytest.raises(BadInput, match="expect cameras"):
        checkpoint.load(path, None, ("wrist",))
    junk = tmp_path / "junk.safetensors"
    junk.write_bytes(b"not a checkpoint")
    with pytest.raises(BadInput, match="not a safetensors checkpoint"):
        checkpoint.load(junk)


def test_corrupt_episode_is_skipped(tmp_path: Path) -> None:
    store = EpisodeStore(tmp_path)
    ep = Episode("s", np.zeros((3, 2, 64, 64, 3), np.uint8), np.zeros((2, 5), np.float32), np.zeros(3, np.int16))
    store.append(ep)
    store.append(ep)
    (tmp_path / "000001" / "obs.npy").write_bytes(b"truncated")
    again = EpisodeStore(tmp_path)
    assert len(again) == 1 and any("do not match" in p for p in again.problems)


def test_a_learned_skill_sees_pixels_only() -> None:
    """While a learned skill decides, every privileged accessor of the simulator raises."""
    from sim import samplers, truth
    from sim.scene import DeskScene

    def forbidden(*_: object, **__: object) -> None:
        raise AssertionError("a learned skill read the simulator's privileged state")

    privileged = ("pose", "link_pose", "ee_pose", "location_q", "aabb", "finger_gap", "snapshot", "drawer_point")
    with DeskScene(cameras=TINY.cameras) as scene:
        samplers.sample_skill(scene, "open-cabinet", np.random.default_rng(0))
        model = EmberModel(TINY)
        model.add_stage("open-cabinet/opened")
        policy = EmberPolicy(model, ["open-cabinet/opened"], TINY, SPACE)
        for _ in range(5):
            obs = scene.render()
            with pytest.MonkeyPatch.context() as mp:  # the world may read itself; the skill may not
                for name in privileged:
                    mp.setattr(DeskScene, name, forbidden)
                mp.setattr(truth, "ground_truth", forbidden)
                action = policy.act(obs)
            scene.step(action)


def _scripted_policy(
    monkeypatch: pytest.MonkeyPatch,
    script: list[tuple[float, ...]],
    stages: tuple[str, ...] = ("open-cabinet/reach", "open-cabinet/opened"),
    done: Callable[[np.ndarray], float] | None = None,
    **mpc: object,
) -> EmberPolicy:
    """A skill (two stages unless told) whose classifiers say, frame by frame, what ``script`` says."""
    model = EmberModel(TINY)
    for s in stages:
        model.add_stage(s)
    frames, frame = iter(script), [(0.0, 0.0)]

    def prob(z: torch.Tensor, stage: str) -> torch.Tensor:
        if stage == stages[0]:  # the policy reads its stages in order, once per frame
            frame[0] = next(frames)
        return torch.tensor([frame[0][stages.index(stage)]])

    monkeypatch.setattr(model, "success_prob", prob)
    cfg = TINY.model_copy(update={"mpc": TINY.mpc.model_copy(update=mpc)})
    return EmberPolicy(model, list(stages), cfg, SPACE, done=done)


def _stages_worked_on(policy: EmberPolicy, frames: int) -> list[int]:
    """The stage the policy is in after each of ``frames`` observations (its script's readings)."""
    obs = np.zeros((len(TINY.cameras), 64, 64, 3), np.uint8)
    ks = []
    for _ in range(frames):
        policy.observe(obs)
        ks.append(policy.k)
    return ks


THREE_STAGES = ("open-left-drawer/at-handle", "open-left-drawer/handle-grasped", "open-left-drawer/opened")


@pytest.mark.parametrize(
    ("frames", "in_order", "done_at"),
    [(1, False, 1), (2, False, 2), (1, True, 3), (2, True, 4), (5, False, None)],
)
def test_a_skill_is_done_when_its_stop_rule_says_so(
    monkeypatch: pytest.MonkeyPatch, frames: int, in_order: bool, done_at: int | None
) -> None:
    """Paper: the last stage's classifier fires once. Ours: on n frames running, and/or after its stages."""
    # The last fires at frame 1 before the first ever has, the first at frame 3, the last at 3 and
    # 4, then a frame without.
    script = [(0.1, 0.2), (0.1, 0.9), (0.2, 0.8), (0.9, 0.9), (0.1, 0.7), (0.1, 0.2)]
    policy = _scripted_policy(monkeypatch, script, stop_frames=frames, stop_in_order=in_order)
    obs = np.zeros((len(TINY.cameras), 64, 64, 3), np.uint8)
    done = []
    for _ in script:
        policy.observe(obs)
        done.append(policy.succeeded)
    assert done.index(True) == done_at if done_at is not None else not any(done)


def test_a_skill_stopped_by_the_grounding_counts_its_readings_not_its_classifier(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """Ours (mpc.stop_by: grounding): the stop rule counts the frames the grounding reads the effects on."""
    script = [(0.9, 0.9), (0.9, 0.9), (0.9, 0.2), (0.9, 0.2), (0.9, 0.2)]  # the last classifier fires first
    effects = iter([0.2, 0.2, 0.9, 0.9, 0.9])
    policy = _scripted_policy(monkeypatch, script, done=lambda obs: next(effects), stop_frames=2)
    obs = np.zeros((len(TINY.cameras), 64, 64, 3), np.uint8)
    done = []
    for _ in script:
        policy.observe(obs)
        done.append(policy.succeeded)
    assert done == [False, False, False, True, True], "two frames of the effects read, whatever the classifier"
    assert _stages_worked_on(_scripted_policy(monkeypatch, script, done=lambda obs: 0.0), 2) == [1, 1], (
        "the stages still follow their classifiers"
    )


def test_the_stop_rule_names_parse_and_refuse_with_a_hint() -> None:
    """``--stop``: paper, or n=K, in-order and grounding joined by commas; stop_rule_name inverts it."""
    from ember_tamp.learning.config import stop_rule, stop_rule_name

    rule = stop_rule("grounding,n=5")
    assert rule == {"stop_frames": 5, "stop_in_order": False, "stop_by": "grounding"}
    assert stop_rule_name(*rule.values()) == "grounding,n=5"
    assert stop_rule("paper") == {"stop_frames": 1, "stop_in_order": False, "stop_by": "classifier"}
    assert stop_rule_name(1, False) == "paper"
    with pytest.raises(BadInput, match="unknown stop rule 'grounded'") as e:
        stop_rule("grounded,n=2")
    assert e.value.problems[0].hint == "grounding"


@pytest.mark.parametrize(("frames", "moved_at"), [(1, 1), (3, 6)])
def test_a_skill_moves_on_when_its_stage_classifier_has_fired_long_enough(
    monkeypatch: pytest.MonkeyPatch, frames: int, moved_at: int
) -> None:
    """Paper: the stage's classifier fires once. Ours (mpc.advance_frames): on n frames running."""
    script = [(p, 0.0) for p in (0.1, 0.9, 0.9, 0.2, 0.9, 0.9, 0.9, 0.1)]  # the first stage's classifier
    policy = _scripted_policy(monkeypatch, script, advance_frames=frames)
    ks = _stages_worked_on(policy, len(script))
    assert ks.index(1) == moved_at and ks[moved_at:] == [1] * (8 - moved_at), "and it never goes back"


def test_with_the_recheck_rule_a_skill_works_on_its_first_stage_not_yet_held(monkeypatch: pytest.MonkeyPatch) -> None:
    """Ours (mpc.stage_rule: recheck): the stage is read afresh each frame, so a lost stage is worked on again."""
    script = [(p, 0.0) for p in (0.1, 0.9, 0.2, 0.9, 0.9, 0.1)]  # the first stage's classifier
    policy = _scripted_policy(monkeypatch, script, stage_rule="recheck")
    assert _stages_worked_on(policy, len(script)) == [0, 1, 0, 1, 1, 0]


@pytest.mark.parametrize(
    ("rule", "expected"), [("advance", [0, 2, 2, 2, 2]), ("recheck", [0, 2, 0, 2, 0]), ("furthest", [0, 2, 0, 2, 0])]
)
def test_a_skipped_stage_is_passed_over(monkeypatch: pytest.MonkeyPatch, rule: str, expected: list[int]) -> None:
    """Ours (mpc.skip_stages): the middle stage never acts and its classifier moves nothing."""
    # The first stage's classifier fires at frames 1, 3; the skipped middle one at 2 and 4 (alone).
    script = [(0.1, 0.1, 0.0), (0.9, 0.1, 0.0), (0.1, 0.9, 0.0), (0.9, 0.9, 0.0), (0.1, 0.9, 0.0)]

    def stages_worked_on(**mpc: object) -> list[int]:
        policy = _scripted_policy(monkeypatch, script, THREE_STAGES, stage_rule=rule, **mpc)
        return _stages_worked_on(policy, len(script))

    assert stages_worked_on(skip_stages=("handle-grasped",)) == expected
    from ember_tamp.learning.config import mpc_option

    assert stages_worked_on(**mpc_option("skip_stages=handle-grasped")) == expected, "as --mpc gives it"
    assert 1 in stages_worked_on(), "without the skip the middle stage acts"


@pytest.mark.parametrize(
    ("rule", "expected"), [("advance", [0, 1, 2, 2, 2]), ("recheck", [0, 1, 0, 2, 0]), ("furthest", [0, 1, 2, 2, 0])]
)
def test_with_the_furthest_rule_a_skill_works_past_the_furthest_stage_that_holds(
    monkeypatch: pytest.MonkeyPatch, rule: str, expected: list[int]
) -> None:
    """Ours (mpc.stage_rule: furthest): the hand at the handle, then the handle held and the hand no longer 'at' it."""
    script = [(0.1, 0.1, 0.0), (0.9, 0.1, 0.0), (0.1, 0.9, 0.0), (0.9, 0.9, 0.0), (0.1, 0.1, 0.0)]
    policy = _scripted_policy(monkeypatch, script, THREE_STAGES, stage_rule=rule)
    assert _stages_worked_on(policy, len(script)) == expected


@pytest.mark.parametrize("rule", ["recheck", "furthest"])
def test_the_rules_that_read_afresh_refuse_a_count_before_moving_on(rule: str) -> None:
    """advance_frames belongs to the rule that moves on for good; with recheck or furthest the configuration says so."""
    with pytest.raises(ValidationError, match="advance_frames"):
        MPCConfig(stage_rule=rule, advance_frames=3)


@pytest.mark.parametrize("method", ["ember-no-dynamics", "ember-no-vae", "bee", "ember-skill-reward"])
def test_comparison_methods_train_and_act(tmp_path: Path, method: str) -> None:
    """Each comparison method is a configuration of the same code: it trains and it acts."""
    spec = _examples(tmp_path, "open-cabinet")
    cfg = TINY.model_copy(update={"method": method, "max_trajectories": 2, "min_trajectories": 1, "window": 1})
    trainer = Trainer(cfg, tmp_path / "run", load_domain(DOMAIN), {spec.name: spec})  # type: ignore[attr-defined, dict-item]
    trainer.train([spec.name])  # type: ignore[attr-defined]
    trainer.close()
    _, meta = checkpoint.load(tmp_path / "run" / "model.safetensors")
    expected = 1 if method == "ember-skill-reward" else 3
    assert len(meta["stages"]) == expected and meta["config"]["method"] == method


def test_d_records_which_stages_truly_held_beside_the_atoms(tmp_path: Path) -> None:
    """Each episode's privileged record says, per frame, which of its skill's stages truly held."""
    spec = _examples(tmp_path, "open-cabinet")
    cfg = TINY.model_copy(update={"max_trajectories": 2, "min_trajectories": 1, "window": 1, "reset_start": 1.0})
    trainer = Trainer(cfg, tmp_path / "run", load_domain(DOMAIN), {spec.name: spec})  # type: ignore[attr-defined, dict-item]
    trainer.train([spec.name])  # type: ignore[attr-defined]
    trainer.close()
    D = EpisodeStore(tmp_path / "run" / "data", readonly=True)
    names = {s.name for s in spec.stages}  # type: ignore[attr-defined]
    for e in D.entries:
        record = D.record(e.index)
        reached = record["info"]["stages"]
        assert len(reached) == len(record["truth"]) == len(D.obs(e.index))
        assert all(set(r) <= names for r in reached)
        # the final stage's condition is an atom: the two records agree frame by frame
        assert [("opened" in r) for r in reached] == [("(opened cabinet)" in a) for a in record["truth"]]


def test_a_reset_schedule_moves_the_starts_by_trajectory_count(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """``reset_schedule``: each trajectory's start follows the level in effect at its count."""
    from sim import resets

    levels = [
        {"after": 1, "start": 1.0, "jitter_cm": 1.0, "height_cm": 1.0},
        {"after": 2, "start": 1.0, "jitter_cm": 3.0, "height_cm": 6.0, "path": 0.5},
        {"after": 3, "start": 0.0, "jitter_cm": 4.0, "height_cm": 8.0},
    ]
    cfg = TINY.model_copy(update={"max_trajectories": 4, "min_trajectories": 4, "window": 1, "reset_solve": 0.5})
    cfg = LearnerConfig.model_validate({**cfg.model_dump(), "reset_start": 1.0, "reset_schedule": levels})
    assert [cfg.reset_at(i) for i in range(5)] == [
        (1.0, 4.0, 8.0, 1.0, 0.5),
        (1.0, 1.0, 1.0, 1.0, 0.0),
        (1.0, 3.0, 6.0, 0.5, 0.0),
    ] + [(0.0, 4.0, 8.0, 1.0, 0.0)] * 2
    real, asked = resets.approach, []

    def approach(
        scene: Any, action: str, targets: Any, rng: Any, jitter_cm: float, height_cm: float, share: float
    ) -> Any:
        asked.append((jitter_cm, height_cm, share))
        return real(scene, action, targets, rng, jitter_cm, height_cm, share)

    real_solve, solved = resets.solve_part, []

    def solve_part(scene: Any, action: str, targets: Any, share: float, goal: Any) -> int:
        solved.append((share, goal))
        return real_solve(scene, action, targets, share, goal)

    monkeypatch.setattr(resets, "approach", approach)
    monkeypatch.setattr(resets, "solve_part", solve_part)
    spec = _examples(tmp_path, "grasp-from-desk")
    trainer = Trainer(cfg, tmp_path / "run", load_domain(DOMAIN), {spec.name: spec})  # type: ignore[attr-defined, dict-item]
    trainer.train([spec.name])  # type: ignore[attr-defined]
    trainer.close()
    assert asked[:2] == [(4.0, 8.0, 1.0), (1.0, 1.0, 1.0)]  # the fourth starts at home
    assert len(asked) == 3 and asked[2][:2] == (3.0, 6.0) and 0.5 <= asked[2][2] < 1.0  # part of the way
    # Only the first start (reset_solve 0.5, the levels' solve 0) goes part way through the solution.
    assert len(solved) == 1 and 0.0 <= solved[0][0] < 0.5 and solved[0][1] == spec.stages[-1].when
    with pytest.raises(ValueError, match="must exceed"):
        LearnerConfig.model_validate({"reset_schedule": [levels[1], levels[0]]})


FROZEN = TINY.model_copy(
    update={"schedule": "frozen-latent", "pretrain_trajectories": 2, "pretrain_updates": 3, "pretrain_batch": 2}
)


def test_frozen_latent_schedule_pretrains_once_and_freezes_the_encoder(tmp_path: Path) -> None:
    spec = _examples(tmp_path, "close-right-drawer")
    domain = load_domain(DOMAIN)
    run = tmp_path / "run"
    trainer = Trainer(FROZEN, run, domain, {spec.name: spec})  # type: ignore[attr-defined, dict-item]

    with pytest.raises(Stop):
        trainer.train([spec.name], on_event=stop_after_the_first_trajectory)  # type: ignore[attr-defined]
    trainer.close()
    encoder = {k: v.clone() for k, v in trainer.model.f_enc.state_dict().items()}
    progress = json.loads((run / "progress.json").read_text())
    assert progress["_pretrain"]["trajectories"] == {"close-right-drawer": 2}
    assert progress["_pretrain"]["updates"] == 3
    # Random-action data first (2), then the skill's own first trajectory.
    assert len(EpisodeStore(run / "data")) == 3
    resumed = Trainer(FROZEN, run, domain, {spec.name: spec})  # type: ignore[attr-defined, dict-item]
    resumed.train([spec.name])  # type: ignore[attr-defined]
    resumed.close()
    state = json.loads((run / "progress.json").read_text())
    assert state["_pretrain"]["updates"] == 3, "a resumed run does not pretrain again"
    assert state["close-right-drawer"]["done"]
    assert len(EpisodeStore(run / "data")) == 2 + state["close-right-drawer"]["trajectories"]
    for k, v in resumed.model.f_enc.state_dict().items():  # frozen after the pretraining
        assert torch.equal(v, encoder[k]), k


def _head_loss_calls_beside_a_foreign_episode(
    tmp_path: Path, cfg: LearnerConfig
) -> tuple[list[tuple[object, ...]], torch.Tensor, torch.Tensor]:
    """Train close-right-drawer for one trajectory with another skill's black-frame episode in D.

    Returns the arguments of every ``_head_losses`` call, the skill's own latents and the
    foreign episode's (told apart easily).
    """
    spec = _examples(tmp_path, "close-right-drawer")
    trainer = Trainer(cfg, tmp_path / "run", load_domain(DOMAIN), {spec.name: spec})  # type: ignore[attr-defined, dict-item]
    T = 8
    trainer.D.append(
        Episode(
            "other", np.zeros((T + 1, 2, 64, 64, 3), np.uint8), np.zeros((T, 5), np.float32), np.zeros(T + 1, np.int16)
        )
    )
    calls: list[tuple[object, ...]] = []
    head_losses = trainer._head_losses

    def spy(*args: object) -> dict[str, torch.Tensor]:
        calls.append(args)
        return head_losses(*args)  # type: ignore[arg-type]

    trainer._head_losses = spy  # type: ignore[method-assign]
    trainer.train([spec.name])  # type: ignore[attr-defined]
    trainer.close()
    own = torch.cat([trainer._latent(e.index)[0] for e in trainer.D.entries if e.skill == spec.name])  # type: ignore[attr-defined]
    return calls, own, trainer._latent(0)[0]


def test_skill_negatives_come_from_the_skills_own_trajectories(tmp_path: Path) -> None:
    cfg = FROZEN.model_copy(update={"skill_negatives": 0.5, "max_trajectories": 1, "min_trajectories": 1})
    calls, own, foreign = _head_loss_calls_beside_a_foreign_episode(tmp_path, cfg)
    extras = [c[4] for c in calls]
    assert extras and all(x is not None for x in extras)
    for x in extras:
        assert isinstance(x, torch.Tensor)
        assert len(x) == cfg.batch_size * (cfg.mpc.L + 1)  # half of the negatives: as many as the windows'
        assert torch.cdist(x, own).amin(dim=1).max() < 1e-5
        assert torch.cdist(x, foreign).amin(dim=1).min() > 1e-3


def test_head_data_skill_trains_the_heads_on_the_skills_own_windows(tmp_path: Path) -> None:
    """With head_data: skill the heads see only windows of the skill's own trajectories (f_T all of D)."""
    cfg = FROZEN.model_copy(update={"head_data": "skill", "max_trajectories": 1, "min_trajectories": 1})
    calls, own, foreign = _head_loss_calls_beside_a_foreign_episode(tmp_path, cfg)
    assert calls
    for call in calls:
        z = call[1]
        assert isinstance(z, torch.Tensor)
        flat = z.reshape(-1, z.shape[-1])
        assert torch.cdist(flat, own).amin(dim=1).max() < 1e-5
        assert torch.cdist(flat, foreign).amin(dim=1).min() > 1e-3
    with pytest.raises(ValueError, match="frozen-latent"):
        LearnerConfig(head_data="skill")


def test_frames_a_person_labels_join_their_stages_positives_and_survive_a_resume(tmp_path: Path) -> None:
    """label_queries: the asked frames carry the person's answers; frames said to hold a stage are its positives."""
    spec = _examples(tmp_path, "close-right-drawer")
    key = f"{spec.name}/closed"  # type: ignore[attr-defined]
    cfg = FROZEN.model_copy(update={"label_queries": 2, "max_trajectories": 2, "min_trajectories": 2})
    domain = load_domain(DOMAIN)
    trainer = Trainer(cfg, tmp_path / "run", domain, {spec.name: spec})  # type: ignore[attr-defined, dict-item]
    # An episode of the skill in which the person said the stage holds at frames 2 and 5 only.
    T = 6
    said = np.full((T + 1, 1), -1, np.int8)
    said[[1, 3], 0], said[[2, 5], 0] = 0, 1
    frames = np.random.default_rng(0).integers(0, 255, (T + 1, 2, 64, 64, 3), dtype=np.uint8)
    trainer.D.append(Episode(spec.name, frames, np.zeros((T, 5), np.float32), np.zeros(T + 1, np.int16), labels=said))  # type: ignore[attr-defined]
    trainer.train([spec.name])  # type: ignore[attr-defined]
    trainer.close()
    own = [e.index for e in trainer.D.entries if e.skill == spec.name][1:]  # type: ignore[attr-defined]
    collected = [i for i in own if "labels" in trainer.D.steps(i)]
    assert len(own) == cfg.pretrain_trajectories + 2, "the random-action episodes and the two collected"
    assert len(collected) == 2, "random-action episodes are not asked about"
    asked = 0
    for index in collected:
        labels = trainer.D.steps(index)["labels"]
        truly = trainer.D.record(index)["info"]["stages"]
        rows = np.flatnonzero(labels[:, 0] >= 0)
        assert list(rows) == [cfg.H_train // 2, cfg.H_train], "evenly spaced, the last frame among them"
        assert all(labels[t, 0] == ("closed" in truly[t]) for t in rows)
        asked += int((labels[:, 0] == 1).sum())
    positives = trainer._z_positives[key]
    examples = len(trainer._examples[key])
    assert len(positives) == examples + 2 + asked
    z = trainer._latent(0)[0]
    assert torch.cdist(z[[2, 5]], positives[examples:]).amin(dim=1).max() < 1e-6
    assert torch.cdist(z[[0, 1, 3, 4, 6]], positives).amin(dim=1).min() > 1e-6, "unasked and said-not frames stay out"
    # ... and out of the stage's negatives: the frames said to hold it are dropped there, no others.
    said_holds = trainer._said_holds(key, [(0, t) for t in range(T + 1)])
    assert said_holds.tolist() == [t in (2, 5) for t in range(T + 1)]
    seen: list[torch.Tensor] = []
    real_loss = losses.classifier_loss

    def spy(model, stage, pos, neg, prior, *mixup):  # type: ignore[no-untyped-def]
        seen.append(neg)
        return real_loss(model, stage, pos, neg, prior, *mixup)

    window = z[None]  # one window, the whole episode
    actions = torch.zeros(1, T, 5)
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(losses, "classifier_loss", spy)
        trainer._head_losses([key], window, actions, lambda s: positives[:4], said={key: said_holds})
        trainer._head_losses([key], window, actions, lambda s: positives[:4])
    assert torch.equal(seen[0], z[[0, 1, 3, 4, 6]]) and torch.equal(seen[1], z)
    resumed = Trainer(cfg, tmp_path / "run", domain, {spec.name: spec})  # type: ignore[attr-defined, dict-item]
    resumed.train([spec.name])  # type: ignore[attr-defined]  (done: it only reads its pools again)
    resumed._load_examples(spec)  # type: ignore[arg-type]
    resumed._read_labels(spec)  # type: ignore[arg-type]
    resumed.close()
    assert torch.allclose(resumed._z_positives[key], positives)
    with pytest.raises(ValueError, match="frozen-latent"):
        LearnerConfig(label_queries=1)


def test_a_truth_reward_reads_the_stages_that_truly_held(tmp_path: Path) -> None:
    """reward: truth (a diagnostic): Eq. 4's reward and the collecting policy's stages are the simulator's truth."""
    spec = _examples(tmp_path, "close-right-drawer")
    key = f"{spec.name}/closed"  # type: ignore[attr-defined]
    cfg = FROZEN.model_copy(
        update={"reward": "truth", "head_data": "skill", "max_trajectories": 1, "min_trajectories": 1}
    )
    trainer = Trainer(cfg, tmp_path / "run", load_domain(DOMAIN), {spec.name: spec})  # type: ignore[attr-defined, dict-item]
    given: list[torch.Tensor | None] = []
    real_target = losses.q_target

    def spy(*args, **kwargs):  # type: ignore[no-untyped-def]
        given.append(args[7] if len(args) > 7 else kwargs.get("r"))
        return real_target(*args, **kwargs)

    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(losses, "q_target", spy)
        trainer.train([spec.name])  # type: ignore[attr-defined]
    trainer.close()
    assert given and all(r is not None and set(r.tolist()) <= {0.0, 1.0} for r in given)
    (last,) = [e.index for e in trainer.D.entries][-1:]
    record = trainer.D.record(last)["info"]
    held = [("closed" in frame) for frame in record["stages"]]
    frames = skill_config(spec, cfg).mpc.stop_frames  # type: ignore[arg-type]
    assert record["believed"] == all(held[-frames:]), "the collecting policy believed what truly held"
    L = cfg.mpc.L
    assert trainer._truly_holds(key, [(last, 0), (last, 1)], L).tolist() == held[1 : L + 1] + held[2 : L + 2]
    # The target takes the reward it is given: 1 at success, gamma times the bootstrap elsewhere.
    z = torch.zeros(3, cfg.z_dim)
    ones = losses.q_target(trainer.model, key, z, trainer.space, 4, 0.9, r=torch.ones(3))
    assert torch.equal(ones, torch.ones(3))
    # The policy told its stages reads them and not its classifiers.
    told = EmberPolicy(trainer.model, [key], cfg, trainer.space, told=lambda: [True])
    told.observe(np.zeros((2, 64, 64, 3), np.uint8))
    assert told.probs == [1.0] and told.succeeded
    with pytest.raises(ValueError, match="head_data: skill"):
        LearnerConfig(schedule="frozen-latent", reward="truth")
    # Exporting such a run says it is a diagnostic, not a skill to ship.
    from typer.testing import CliRunner

    from ember_tamp.cli import app

    r = CliRunner().invoke(app, ["export", "--run", str(tmp_path / "run"), "--out", str(tmp_path / "w.safetensors")])
    assert r.exit_code == 0, r.stdout + r.stderr
    assert "reward: truth" in " ".join(r.stderr.split()) and "must not ship" in " ".join(r.stderr.split())


class _StubHeads:
    """Heads that read a frame by its place in its batch: the item at the drawer on even frames, held on frame 2."""

    atoms = ("(at ? right-drawer)", "(grasped robot)")

    def logits(self, obs: np.ndarray) -> dict[str, np.ndarray]:
        rows = np.arange(len(obs))
        return {
            "(at ? right-drawer)": np.where(rows % 2 == 0, 1.0, -1.0),
            "(grasped robot)": np.where(rows == 2, 1.0, -1.0),
        }


def test_a_grounding_reward_is_the_heads_reading_of_the_last_stage(tmp_path: Path) -> None:
    """reward: grounding: Eq. 4's reward at the last stage is the heads' reading of the action's effects, per frame."""
    from ember_tamp.grounding import heads as heads_module

    spec = _examples(tmp_path, "place-in-right-drawer")
    first, last = (f"{spec.name}/{s.name}" for s in spec.stages)  # type: ignore[attr-defined]
    cfg = FROZEN.model_copy(
        update={"reward": "grounding", "head_data": "skill", "max_trajectories": 1, "min_trajectories": 1}
    )
    trainer = Trainer(cfg, tmp_path / "run", load_domain(DOMAIN), {spec.name: spec})  # type: ignore[attr-defined, dict-item]
    given: dict[str, list[torch.Tensor | None]] = {first: [], last: []}
    real_target = losses.q_target

    def spy(*args, **kwargs):  # type: ignore[no-untyped-def]
        given[args[1]].append(args[7] if len(args) > 7 else kwargs.get("r"))
        return real_target(*args, **kwargs)

    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(heads_module, "load", lambda *a: _StubHeads())
        mp.setattr(losses, "q_target", spy)
        trainer.train([spec.name])  # type: ignore[attr-defined]
        assert trainer._heads_for(spec.name)[1] == ["(at ? right-drawer)", "(not (grasped robot))"]  # type: ignore[attr-defined]
    trainer.close()
    # The earlier stage keeps its classifier's reward; the last takes the heads' (0 or 1).
    assert given[first] and all(r is None for r in given[first])
    assert given[last] and all(r is not None and set(r.tolist()) <= {0.0, 1.0} for r in given[last])
    (episode,) = [e.index for e in trainer.D.entries if e.skill == spec.name and e.length > 0][-1:]
    frames = len(trainer.D.obs(episode))
    held = [f % 2 == 0 and f != 2 for f in range(frames)]  # at the drawer and not held, per the stub
    assert trainer._effects_seen(episode, spec.name).tolist() == held  # type: ignore[attr-defined]
    L = cfg.mpc.L
    read = trainer._heads_read(spec.name, [(episode, 0), (episode, 1)], L).tolist()  # type: ignore[attr-defined]
    assert read == held[1 : L + 1] + held[2 : L + 2]
    assert trainer.progress[spec.name]["heads"] == [any(held)]
    with pytest.raises(ValueError, match="head_data: skill"):
        LearnerConfig(schedule="frozen-latent", reward="grounding")
    # Heads that read none of the action's effects are refused, by name.
    blind = Trainer(cfg, tmp_path / "blind", load_domain(DOMAIN), {spec.name: spec})  # type: ignore[attr-defined, dict-item]
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(heads_module, "load", lambda *a: type("H", (), {"atoms": ["(opened cabinet)"]})())
        with pytest.raises(BadInput, match="read none of place-in-right-drawer's effects"):
            blind.train([spec.name])  # type: ignore[attr-defined]
    assert not blind.D.entries, "refused before collecting anything"
    blind.close()


def test_classifier_noise_perturbs_latents_only(tmp_path: Path) -> None:
    domain = load_domain(DOMAIN)
    z = torch.zeros(4000, 8)
    quiet = Trainer(FROZEN, tmp_path / "a", domain, {})
    assert torch.equal(quiet._noisy(z), z)
    noisy = Trainer(FROZEN.model_copy(update={"classifier_noise": 1.5}), tmp_path / "b", domain, {})
    assert abs(float(noisy._noisy(z).std()) - 1.5) < 0.05
    pixels = Trainer(
        TINY.model_copy(update={"method": "ember-no-vae", "classifier_noise": 1.5}), tmp_path / "c", domain, {}
    )
    image = torch.rand(2, 6, 64, 64)
    assert torch.equal(pixels._noisy(image), image)


def test_shipped_weights_are_fp16_without_targets_and_act_the_same(tmp_path: Path) -> None:
    from safetensors import safe_open

    domain = load_domain(DOMAIN)
    model = EmberModel(TINY)
    model.add_stage("close-right-drawer/closed")
    full, shipped = tmp_path / "full.safetensors", tmp_path / "shipped.safetensors"
    checkpoint.save(model, full, domain.sha256)
    checkpoint.save(model, shipped, domain.sha256, half=True, shipping=True)
    assert shipped.stat().st_size < full.stat().st_size / 2
    with safe_open(str(shipped), framework="pt") as f:
        keys = list(f.keys())
        assert not any(k.startswith("f_Q_target.") for k in keys)
        assert all(f.get_tensor(k).dtype == torch.float16 for k in keys if "weight" in k)
    loaded, _ = checkpoint.load(shipped, domain.sha256)
    obs = torch.randint(0, 255, (3, 2, 64, 64, 3), dtype=torch.uint8)
    z0, z1 = model.encode(obs), loaded.encode(obs)
    assert torch.allclose(z0, z1, atol=2e-2)
    a = torch.zeros(3, 5)
    q_target = loaded.Q("close-right-drawer/closed", target=True)(z1, a)
    assert torch.equal(q_target, loaded.Q("close-right-drawer/closed")(z1, a)), "targets start as copies of Q"


def test_a_resumed_run_may_raise_its_budget_but_not_change_the_model(tmp_path: Path) -> None:
    spec = _examples(tmp_path, "close-right-drawer")
    domain = load_domain(DOMAIN)
    run = tmp_path / "run"
    few = TINY.model_copy(update={"target_success": 1.1, "max_trajectories": 2})  # stops at its budget
    trainer = Trainer(few, run, domain, {spec.name: spec})  # type: ignore[attr-defined, dict-item]
    trainer.train([spec.name])  # type: ignore[attr-defined]
    trainer.close()
    more = few.model_copy(update={"max_trajectories": 3})
    resumed = Trainer(more, run, domain, {spec.name: spec})  # type: ignore[attr-defined, dict-item]
    state = resumed.train([spec.name])[spec.name]  # type: ignore[attr-defined]
    resumed.close()
    assert state["trajectories"] == 3 and state["done"]
    with pytest.raises(BadInput, match="differs in lr"):
        Trainer(more.model_copy(update={"lr": 1e-3}), run, domain, {spec.name: spec})  # type: ignore[attr-defined, dict-item]
    # The starts may change for the trajectories still to come (a curriculum begun later), not for those collected.
    level = {"start": 1.0, "jitter_cm": 1.0, "height_cm": 1.0}
    for after, allowed in ((3, True), (2, False)):
        later = LearnerConfig.model_validate({**more.model_dump(), "reset_schedule": [{"after": after, **level}]})
        if allowed:
            Trainer(later, run, domain, {spec.name: spec}).close()  # type: ignore[attr-defined, dict-item]
        else:
            with pytest.raises(BadInput, match="differs in reset_schedule"):
                Trainer(later, run, domain, {spec.name: spec})  # type: ignore[attr-defined, dict-item]
    with pytest.raises(BadInput, match="differs in reset_start"):
        Trainer(more.model_copy(update={"reset_start": 0.5}), run, domain, {spec.name: spec})  # type: ignore[attr-defined, dict-item]
    # A run begun before a setting existed (its checkpoint's configuration lacks the key) resumes.
    from safetensors import safe_open
    from safetensors.torch import load_file, save_file

    with safe_open(str(run / "model.safetensors"), framework="pt") as f:
        meta = json.loads(f.metadata()["ember"])
    del meta["config"]["recon_foreground"]
    save_file(load_file(str(run / "model.safetensors")), str(run / "model.safetensors"), {"ember": json.dumps(meta)})
    Trainer(more, run, domain, {spec.name: spec}).close()  # type: ignore[attr-defined, dict-item]


def test_the_shipped_weights_hold_every_stage_for_this_domain() -> None:
    """weights/ember.safetensors: fp16, under 30 MB, trained for this domain file and these cameras."""
    from ember_tamp import paths
    from ember_tamp.learning.trainer import skill_stages
    from ember_tamp.skillspec import load_skills

    shipped = paths.ROOT / "weights" / "ember.safetensors"
    assert shipped.stat().st_size <= 30 * 2**20
    meta = checkpoint.read_metadata(shipped)
    model, _ = checkpoint.load(shipped, load_domain(DOMAIN).sha256, tuple(LearnerConfig().cameras))
    wanted = {s for spec in load_skills().values() for s in skill_stages(spec, model.cfg)}
    assert wanted <= set(model.stages)
    assert set(meta["training"]) >= {spec for spec in load_skills()}, "the training record of every skill"
    assert model.cfg == LearnerConfig.load(paths.ROOT / "configs" / "ember-cpu-staged.yaml"), (
        "the committed configuration"
    )


def _fit_toy(prior: float, steps: int = 400) -> torch.Tensor:
    """A 1-D classifier of examples N(2, 0.5) against unlabelled data, 80 % of it examples-like."""
    g = torch.Generator().manual_seed(0)
    head = torch.nn.Sequential(torch.nn.Linear(1, 16), torch.nn.ELU(), torch.nn.Linear(16, 1))
    opt = torch.optim.Adam(head.parameters(), 1e-2)
    for _ in range(steps):
        pos = 2 + 0.5 * torch.randn(64, 1, generator=g)
        is_pos = torch.rand(256, 1, generator=g) < 0.8
        noise = 0.5 * torch.randn(256, 1, generator=g)
        unl = torch.where(is_pos, 2 + noise, -2 + noise)
        loss = losses.classifier_head_loss(lambda x: head(x).squeeze(-1), pos, unl, prior)
        opt.zero_grad()
        loss.backward()  # type: ignore[no-untyped-call]
        opt.step()
    with torch.no_grad():
        return torch.sigmoid(head(torch.tensor([[2.0], [-2.0]])).squeeze(-1))


def test_eq3_with_a_prior_reads_d_as_unlabelled() -> None:
    """At prior 0 the loss is the balanced Eq. 3; with the true prior (nnPU) the frames of D that
    look like the examples are no longer pushed towards 'not a success'."""
    z_pos, z_neg = torch.randn(5, 3), torch.randn(7, 3)
    head = torch.nn.Linear(3, 1)

    def f(x: torch.Tensor) -> torch.Tensor:
        return head(x).squeeze(-1)

    bce = torch.nn.functional.binary_cross_entropy_with_logits
    eq3 = 0.5 * (bce(f(z_pos), torch.ones(5)) + bce(f(z_neg), torch.zeros(7)))
    assert torch.allclose(losses.classifier_head_loss(f, z_pos, z_neg), eq3)
    assert torch.allclose(losses.classifier_head_loss(f, z_pos, z_neg, 0.0), eq3)
    # D made only of example-like frames: the negatives' risk estimate is below zero, and the
    # loss is its (non-negative) magnitude, as nnPU prescribes.
    with torch.no_grad():
        assert float(losses.classifier_head_loss(f, z_pos, z_pos, 0.9)) >= 0
    p_eq3, p_pu = _fit_toy(0.0), _fit_toy(0.8)
    assert p_eq3[0] < 0.7, "Eq. 3 calls 80 % of D's example-like frames negatives: a weak success"
    assert p_pu[0] > 0.8 and p_pu[1] < 0.1
    assert p_eq3[1] < 0.1


def test_eq3_with_mixup_blends_each_input_towards_the_other_side() -> None:
    """classifier_mixup: an input blended with one of the other side's gets the blended target."""
    z_pos, z_neg = torch.ones(4, 3), -torch.ones(6, 3)
    seen: list[torch.Tensor] = []

    def f(x: torch.Tensor) -> torch.Tensor:
        seen.append(x)
        return torch.zeros(len(x))  # p = 0.5 everywhere: the loss is log 2 whatever the targets

    g = torch.Generator().manual_seed(0)
    torch.manual_seed(0)
    loss = losses.classifier_head_loss(f, z_pos, z_neg, mixup=0.4, generator=g)
    assert torch.allclose(loss, torch.log(torch.tensor(2.0)))
    x_pos, x_neg = seen
    assert x_pos.shape == z_pos.shape and x_neg.shape == z_neg.shape
    lam_pos, lam_neg = (x_pos[:, 0] + 1) / 2, (1 - x_neg[:, 0]) / 2  # how far each stayed on its own side
    assert bool((lam_pos >= 0.5).all() and (lam_neg >= 0.5).all()), "each input stays nearer its own side"
    assert bool((lam_pos < 1).any()), "and is blended"
    # The targets follow the blend: a head that outputs each input's own blend scores lower than
    # one that outputs the hard labels.
    bce = torch.nn.functional.binary_cross_entropy_with_logits
    torch.manual_seed(0)
    g = torch.Generator().manual_seed(0)
    soft = losses.classifier_head_loss(
        lambda x: torch.logit((x[:, 0] + 1) / 2, eps=1e-6), z_pos, z_neg, mixup=0.4, generator=g
    )
    hard = 0.5 * (bce(torch.full((4,), 9.0), lam_pos) + bce(torch.full((6,), -9.0), 1 - lam_neg))
    assert float(soft) < float(hard)
    with pytest.raises(ValueError, match="positive-unlabelled"):
        losses.classifier_head_loss(f, z_pos, z_neg, 0.5, mixup=0.4)


def test_mixup_and_a_prior_are_refused_together() -> None:
    with pytest.raises(ValueError, match="cannot be combined"):
        LearnerConfig(classifier_priors={"close-right-drawer/closed": 0.8}, classifier_mixup=1.0)


def test_reward_holdout_reads_eq4s_reward_on_trajectories_its_classifier_never_saw(tmp_path: Path) -> None:
    """reward_holdout: the classifiers' negatives come from every other of the skill's trajectories,
    the Q-functions' windows from the rest, and a trajectory's side never changes as D grows."""
    from ember_tamp.learning.trainer import holdout_folds

    with pytest.raises(ValueError, match="reward_holdout needs head_data: skill"):
        LearnerConfig(reward_holdout=True)
    spec = _examples(tmp_path, "close-right-drawer")
    cfg = FROZEN.model_copy(
        update={"head_data": "skill", "reward_holdout": True, "max_trajectories": 3, "min_trajectories": 3}
    )
    trainer = Trainer(cfg, tmp_path / "run", load_domain(DOMAIN), {spec.name: spec})  # type: ignore[attr-defined, dict-item]
    trainer.train([spec.name])  # type: ignore[attr-defined]
    own = [e.index for e in trainer.D.entries if e.skill == spec.name]  # type: ignore[attr-defined]
    assert len(own) == 2 + 3, "its random-action episodes and its three trajectories"
    q, neg = holdout_folds(trainer.D, spec.name, own)  # type: ignore[attr-defined]
    assert q == own[1::2] and neg == own[0::2]
    assert holdout_folds(trainer.D, spec.name, own[:3]) == (own[1:2], own[0:3:2]), "sides fixed as D grows"
    assert holdout_folds(trainer.D, spec.name, own[:1]) == (own[:1], []), "one episode: no split yet"
    drawn: list[set[int]] = []
    given: list[torch.Tensor | None] = []
    real_windows, real_heads = trainer._windows_at, trainer._head_losses

    def windows_spy(episodes, B, L):  # type: ignore[no-untyped-def]
        out = real_windows(episodes, B, L)
        drawn.append({i for i, _ in out[2]})
        return out

    def heads_spy(stages, z, a, positives, extra, said, rewards, negatives, done=None):  # type: ignore[no-untyped-def]
        given.append(negatives)
        return real_heads(stages, z, a, positives, extra, said, rewards, negatives, done)

    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(trainer, "_windows_at", windows_spy)
        mp.setattr(trainer, "_head_losses", heads_spy)
        trainer._update_latent(1, trainer.model.stages_of(spec.name), spec.name)  # type: ignore[attr-defined]
    trainer.close()  # type: ignore[attr-defined]
    _, for_q, for_classifier = drawn  # f_T's windows (all of D), then the heads'
    assert for_q <= set(q) and for_classifier <= set(neg)
    assert given[0] is not None and len(given[0]) == cfg.batch_size * (cfg.mpc.L + 1)


def test_every_configuration_shipped_in_configs_loads() -> None:
    """Each recipe docs/results.md cites can be trained from as it stands (a renamed field breaks none silently)."""
    from ember_tamp import paths

    files = sorted((paths.ROOT / "configs").glob("*.yaml"))
    assert len(files) > 40
    for f in files:
        LearnerConfig.load(f)


def test_every_configuration_the_docs_name_is_in_configs_and_none_is_a_copy() -> None:
    """A command in the docs finds its recipe; another draw or budget of one is `--set`, never a copy of it."""
    import re

    from ember_tamp import paths

    root = paths.ROOT
    texts = [root / "README.md", *root.glob("docs/**/*.md"), *root.glob("docs/**/*.sh"), *root.glob("skills/*.yaml")]
    named = {m for t in texts for m in re.findall(r"configs/[\w.-]+\.yaml", t.read_text())}
    assert "configs/ember-cpu-staged.yaml" in named
    assert sorted(n for n in named if not (root / n).exists()) == []
    recipes: dict[str, str] = {}
    for f in sorted((root / "configs").glob("*.yaml")):
        cfg = LearnerConfig.load(f).model_dump(mode="json")
        for setting in ("draw", "max_trajectories"):
            cfg.pop(setting)
        key = json.dumps(cfg, sort_keys=True)
        assert key not in recipes, f"{f.name} is {recipes.get(key)} but for --set draw=N,max_trajectories=N"
        recipes[key] = f.name


def test_n_step_returns_back_a_windows_later_rewards_up_at_once() -> None:
    """n_step: each transition's target runs over up to n of its window's steps, ending at success or on Q'."""
    r = torch.tensor([[0.0, 0.0, 1.0, 0.0, 0.0]])
    q = torch.full((1, 5), 0.5)
    one = r + 0.9 * (1 - r) * q
    assert torch.equal(losses.n_step_returns(r, q, 0.9, 1), one), "n = 1 is the one-step target"
    # From j = 0 the reward two steps on arrives discounted twice; past it, the window's end bootstraps.
    expected = torch.tensor([[0.81, 0.9, 1.0, 0.9 * 0.9 * 0.5, 0.9 * 0.5]])
    assert torch.allclose(losses.n_step_returns(r, q, 0.9, 5), expected)
    # n = 2: one reward step, then Q' (positions 0 and 3 see no reward within two steps).
    assert torch.allclose(losses.n_step_returns(r, q, 0.9, 2), torch.tensor([[0.9 * 0.9 * 0.5, 0.9, 1.0, 0.405, 0.45]]))


def test_n_step_reaches_eq4s_targets_from_the_trainer(tmp_path: Path) -> None:
    """The option flows from the configuration to the targets, over each window's L transitions."""
    with pytest.raises(ValueError, match=r"exceeds mpc\.L"):
        LearnerConfig(n_step=6)
    spec = _examples(tmp_path, "close-right-drawer")
    cfg = FROZEN.model_copy(update={"n_step": 3, "max_trajectories": 1, "min_trajectories": 1})
    trainer = Trainer(cfg, tmp_path / "run", load_domain(DOMAIN), {spec.name: spec})  # type: ignore[attr-defined, dict-item]
    given: list[tuple[int, int, int]] = []
    real_target = losses.q_target

    def spy(model, stage, z_next, *args, **kwargs):  # type: ignore[no-untyped-def]
        given.append((len(z_next), kwargs["n_step"], kwargs["window"]))
        return real_target(model, stage, z_next, *args, **kwargs)

    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(losses, "q_target", spy)
        trainer.train([spec.name])  # type: ignore[attr-defined]
    trainer.close()  # type: ignore[attr-defined]
    L = cfg.mpc.L
    assert given and all(g == (cfg.batch_size * L, 3, L) for g in given)
    # The n-step target is n_step_returns over the one-step target's own reward and bootstrap.
    key = f"{spec.name}/closed"  # type: ignore[attr-defined]
    z = torch.randn(2 * L, cfg.z_dim)
    r = torch.zeros(2 * L)
    r[2] = 1.0  # a success in the first window's third frame

    def target(reward: torch.Tensor, n: int) -> torch.Tensor:
        g = torch.Generator().manual_seed(0)
        return losses.q_target(trainer.model, key, z, trainer.space, 4, 0.9, g, reward, n, L)

    bootstrap = target(torch.zeros(2 * L), 1) / 0.9
    want = losses.n_step_returns(r.view(2, L), bootstrap.view(2, L), 0.9, 3).reshape(-1)
    assert torch.allclose(target(r, 3), want)
    assert not torch.allclose(target(r, 3), target(r, 1))


def test_classifier_priors_are_checked(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match="a share of D"):
        LearnerConfig(classifier_priors={"close-right-drawer/closed": 1.0})
    spec = find_skill("close-right-drawer")
    cfg = TINY.model_copy(update={"classifier_priors": {"close-right-drawer/close": 0.8}})
    with pytest.raises(BadInput, match="did you mean 'close-right-drawer/closed'"):
        Trainer(cfg, tmp_path / "run", load_domain(DOMAIN), {spec.name: spec})


def _pretrained_source(tmp_path: Path) -> tuple[Any, Any, Any]:
    """A frozen-latent run in ``tmp_path/source`` stopped after its first skill trajectory: a pretraining to adopt."""
    spec = _examples(tmp_path, "close-right-drawer")
    domain = load_domain(DOMAIN)
    source = Trainer(FROZEN, tmp_path / "source", domain, {spec.name: spec})  # type: ignore[attr-defined, dict-item]
    with pytest.raises(Stop):
        source.train([spec.name], on_event=stop_after_the_first_trajectory)  # type: ignore[attr-defined]
    source.close()
    return spec, domain, source


def test_a_run_can_start_from_another_runs_pretraining(tmp_path: Path) -> None:
    from ember_tamp.learning.trainer import adopt_pretraining

    spec, domain, source = _pretrained_source(tmp_path)
    cfg = FROZEN.model_copy(update={"classifier_priors": {"close-right-drawer/closed": 0.8}})
    with pytest.raises(BadInput, match="z_dim"):
        adopt_pretraining(tmp_path / "source", tmp_path / "other", cfg.model_copy(update={"z_dim": 4}), domain)
    with pytest.raises(BadInput, match="not a run directory"):
        adopt_pretraining(tmp_path / "nowhere", tmp_path / "other", cfg, domain)

    run = tmp_path / "run"
    assert adopt_pretraining(tmp_path / "source", run, cfg, domain) == 2
    with pytest.raises(BadInput, match="has begun"):
        adopt_pretraining(tmp_path / "source", run, cfg, domain)
    copied, original = EpisodeStore(run / "data"), EpisodeStore(tmp_path / "source" / "data")
    assert len(copied) == 2, "the random-action episodes only, not the source's skill trajectory"
    assert np.array_equal(np.asarray(copied.obs(1)), np.asarray(original.obs(1)))
    trainer = Trainer(cfg, run, domain, {spec.name: spec})  # type: ignore[attr-defined, dict-item]
    assert trainer.model.stages == []
    for k, v in trainer.model.f_enc.state_dict().items():
        assert torch.equal(v, source.model.f_enc.state_dict()[k]), k
    trainer.train([spec.name])  # type: ignore[attr-defined]
    trainer.close()
    state = json.loads((run / "progress.json").read_text())
    assert state["_pretrain"]["updates"] == 3, "the adopted pretraining is not repeated"
    assert state["close-right-drawer"]["done"]


def test_a_run_can_start_on_exported_weights_shared_model(tmp_path: Path) -> None:
    """--pretrained-from WEIGHTS: the weights' f_enc/f_dec/f_T, random-action data of every skill collected anew."""
    from ember_tamp.learning import checkpoint
    from ember_tamp.learning.trainer import adopt_pretraining

    spec, domain, source = _pretrained_source(tmp_path)
    weights = tmp_path / "shipped.safetensors"
    checkpoint.save(source.model, weights, domain.sha256, half=True, shipping=True)
    other = find_skill("close-left-drawer")
    skills = {spec.name: spec, other.name: other}  # type: ignore[attr-defined]
    with pytest.raises(BadInput, match="z_dim"):
        adopt_pretraining(weights, tmp_path / "x", FROZEN.model_copy(update={"z_dim": 4}), domain)
    run, cfg = tmp_path / "run", FROZEN.model_copy(update={"max_trajectories": 1})
    assert adopt_pretraining(weights, run, cfg, domain) == 0
    trainer = Trainer(cfg, run, domain, skills)  # type: ignore[arg-type]
    shipped, _ = checkpoint.load(weights)
    for k, v in trainer.model.f_enc.state_dict().items():
        assert torch.equal(v, shipped.f_enc.state_dict()[k]), k
    trainer.train([spec.name])  # type: ignore[attr-defined]
    trainer.close()
    D = EpisodeStore(run / "data")
    order = [spec.name] * 2 + [other.name] * 2 + [spec.name]  # type: ignore[attr-defined]
    assert [e.skill for e in D.entries] == order, "two random-action episodes of each skill, then the skill's own"
    state = json.loads((run / "progress.json").read_text())
    assert state["_pretrain"]["trajectories"] == {spec.name: 2, other.name: 2}  # type: ignore[attr-defined]
    assert state["_pretrain"]["updates"] == 3 and state["close-right-drawer"]["done"]


def test_the_colour_cue_reads_where_a_small_rarely_seen_object_is() -> None:
    """Grey scenes, a large white block (the arm) and a 3-pixel magenta square (an item), each anywhere."""
    from ember_tamp.learning.models import ColourCue

    rng = np.random.default_rng(0)

    def frames(n: int) -> tuple[np.ndarray, np.ndarray]:
        obs = np.full((n, 2, 64, 64, 3), 110, np.uint8)
        where = rng.integers(4, 58, (n, 2))
        for i, (y, x) in enumerate(where):
            by, bx = rng.integers(0, 44, 2)
            obs[i, :, by : by + 20, bx : bx + 20] = 235
            obs[i, 0, y : y + 3, x : x + 3] = (220, 30, 200)
        return obs, where / 63 * 2 - 1

    train, _ = frames(400)
    cue = ColourCue(cameras=2, image_size=64)
    cue.fit(train)
    obs, where = frames(200)
    f = cue(to_input(obs)).numpy()
    assert f.shape == (200, cue.dim) and np.isfinite(f).all()
    a = np.c_[f, np.ones(len(f))]
    fit, *_ = np.linalg.lstsq(a[:150], where[:150], rcond=None)
    error = np.abs(a[150:] @ fit - where[150:]).mean()
    assert error < 0.1 * np.abs(where[150:] - where[:150].mean(0)).mean(), error


def test_a_run_with_the_colour_cue_fits_it_on_its_own_data(tmp_path: Path) -> None:
    """--pretrained-from weights without the cue: f_enc adopted, the cue fitted on the run's D, f_T fitted afresh."""
    from ember_tamp.learning.trainer import adopt_pretraining

    spec, domain, source = _pretrained_source(tmp_path)
    weights = tmp_path / "shipped.safetensors"
    checkpoint.save(source.model, weights, domain.sha256, half=True, shipping=True)
    cfg = FROZEN.model_copy(update={"cue": "rare-colour", "max_trajectories": 1})
    with pytest.raises(BadInput, match="own latent"):
        adopt_pretraining(weights, tmp_path / "x", cfg, domain, spec.name)
    with pytest.raises(ValueError, match="cue needs schedule: frozen-latent"):
        LearnerConfig(cue="rare-colour")
    run = tmp_path / "run"
    adopt_pretraining(weights, run, cfg, domain)
    trainer = Trainer(cfg, run, domain, {spec.name: spec})
    assert trainer.model.cue is not None and not trainer.model.cue.is_fitted
    with pytest.raises(BadInput, match="never fitted"):
        trainer.model.encode(np.zeros((1, len(cfg.cameras), 64, 64, 3), np.uint8))
    events: list[dict[str, Any]] = []
    trainer.train([spec.name], on_event=events.append)
    trainer.close()
    from rich.progress import Progress

    from ember_tamp.cli import show_training_event

    with Progress(disable=True) as bar:  # every event `ember-tamp train` is given, shown
        tasks: dict[str, Any] = {}
        for event in events:
            show_training_event(bar, tasks, cfg, event)
    assert {"f_T", spec.name} <= set(tasks)
    state = json.loads((run / "progress.json").read_text())["_pretrain"]
    assert state["dynamics_updates"] == cfg.pretrain_updates
    model, _ = checkpoint.load(run / "model.safetensors", domain.sha256)
    assert model.cue is not None and model.cue.is_fitted
    shipped, _ = checkpoint.load(weights)
    for k, v in model.f_enc.state_dict().items():
        assert torch.equal(v, shipped.f_enc.state_dict()[k]), k
    obs = np.array(EpisodeStore(run / "data").obs(0)[:3])
    z = model.encode(obs)
    assert z.shape == (3, cfg.z_dim + model.cue.dim)
    assert torch.equal(z[:, : cfg.z_dim], shipped.encode(obs))
    policy = EmberPolicy(model, model.stages, cfg, SPACE)
    assert policy.act(obs[0]).shape == (5,)
    # A run started from this one's pretraining reads the same latent: its cue and f_T, not refitted.
    again = tmp_path / "again"
    adopt_pretraining(run, again, cfg, domain)
    adopted = Trainer(cfg, again, domain, {spec.name: spec}).model
    assert adopted.cue is not None and adopted.cue.is_fitted
    assert torch.equal(adopted.encode(obs), model.encode(obs))
    assert json.loads((again / "progress.json").read_text())["_pretrain"]["dynamics_updates"] == cfg.pretrain_updates


def test_a_skill_can_train_on_from_exported_weights_heads(tmp_path: Path) -> None:
    """--warm-start: the skill's heads and the f_T its MPC rolled (its own, if grafted) go on; nothing else does."""
    from ember_tamp.learning import checkpoint
    from ember_tamp.learning.trainer import adopt_pretraining

    spec, domain, source = _pretrained_source(tmp_path)
    grafted = copy.deepcopy(source.model)
    own = copy.deepcopy(grafted.f_T)
    torch.nn.init.constant_(own.net[0].weight, 0.5)  # an f_T of its own, unlike the shared one
    grafted.set_dynamics(spec.name, own)  # type: ignore[attr-defined]
    weights = tmp_path / "shipped.safetensors"
    record = {"training": {spec.name: {"trajectories": 7}}}  # type: ignore[attr-defined]
    checkpoint.save(grafted, weights, domain.sha256, record, half=False, shipping=True)
    cfg = FROZEN.model_copy(update={"max_trajectories": 2})
    with pytest.raises(BadInput, match="no heads for skill 'close-left-drawer'"):
        adopt_pretraining(weights, tmp_path / "x", cfg, domain, "close-left-drawer")
    with pytest.raises(BadInput, match="exported weights"):
        adopt_pretraining(tmp_path / "source", tmp_path / "y", cfg, domain, spec.name)  # type: ignore[attr-defined]

    run = tmp_path / "run"
    assert adopt_pretraining(weights, run, cfg, domain, spec.name) == 0  # type: ignore[attr-defined]
    begun, _ = checkpoint.load(run / "model.safetensors")
    assert begun.stages == grafted.stages
    for stage in grafted.stages:
        for k, v in grafted.Q(stage).state_dict().items():
            assert torch.equal(v, begun.Q(stage).state_dict()[k]), (stage, k)
    for k, v in own.state_dict().items():
        assert torch.equal(v, begun.f_T.state_dict()[k]), f"the run's f_T is the skill's own: {k}"
    assert begun.own_dynamics == [], "the run trains one shared f_T"
    state = json.loads((run / "progress.json").read_text())
    assert state["_pretrain"]["warm_start"] == {"skill": spec.name, "from": str(weights), "trajectories": 7}  # type: ignore[attr-defined]
    trainer = Trainer(cfg.model_copy(update={"max_trajectories": 1}), run, domain, {spec.name: spec})  # type: ignore[attr-defined, dict-item]
    trainer.train([spec.name])  # type: ignore[attr-defined]
    trainer.close()
    from ember_tamp.cli import _training_record

    assert _training_record(run)[spec.name] | {"seconds": 0} == {  # type: ignore[attr-defined]
        "trajectories": 1, "seconds": 0, "done": True, "earlier_trajectories": 7,
    }  # fmt: skip


def _source_run(tmp_path: Path, cfg: LearnerConfig) -> tuple[Any, Any, dict[str, Any], Path]:
    """An EMBER run of two close-right-drawer trajectories in ``tmp_path/ember``: a D to fit on."""
    spec = _examples(tmp_path, "close-right-drawer")
    domain, skills = load_domain(DOMAIN), {spec.name: spec}  # type: ignore[attr-defined]
    source = tmp_path / "ember"
    ember = Trainer(cfg.model_copy(update={"max_trajectories": 2}), source, domain, skills)  # type: ignore[arg-type]
    ember.train([spec.name])  # type: ignore[attr-defined]
    ember.close()
    return spec, domain, skills, source


def test_ember_no_vae_fits_on_another_runs_dataset_read_only_and_resumes(tmp_path: Path) -> None:
    """``train --dataset``: pixel heads fitted on the skill's own trajectories of an EMBER run's D."""
    from ember_tamp.learning.offline import DatasetTrainer

    spec, domain, skills, source = _source_run(tmp_path, TINY)
    T = 6  # another skill's trajectory, all white: the fit must never see it
    white = np.full((T + 1, 2, 64, 64, 3), 255, np.uint8)
    other = Episode("other", white, np.zeros((T, 5), np.float32), np.zeros(T + 1, np.int16))
    EpisodeStore(source / "data").append(other)
    (source / "data" / ".000009.tmp").mkdir()  # an episode being written by the source run: left alone
    manifest = (source / "data" / "manifest.jsonl").read_text()

    cfg = TINY.model_copy(update={"method": "ember-no-vae", "dataset_updates": 2})
    fit = DatasetTrainer(cfg, tmp_path / "no-vae", source, domain, skills)  # type: ignore[arg-type]
    seen: list[torch.Tensor] = []
    head_losses = fit._head_losses

    def spy(*args: object) -> dict[str, torch.Tensor]:
        seen.append(args[1])  # type: ignore[arg-type]
        return head_losses(*args)  # type: ignore[arg-type]

    fit._head_losses = spy  # type: ignore[method-assign]
    fit.train([spec.name])  # type: ignore[attr-defined]
    fit.close()
    assert len(seen) == 2 and all(x.shape[:2] == (TINY.batch_size, 2) and x.amin() < 1.0 for x in seen)
    assert all(bool((x.flatten(2).amin(dim=2) < 1.0).all()) for x in seen), "a window of the white episode"
    assert (source / "data" / "manifest.jsonl").read_text() == manifest and (source / "data" / ".000009.tmp").exists()
    resumed = DatasetTrainer(cfg.model_copy(update={"dataset_updates": 3}), tmp_path / "no-vae", source, domain, skills)  # type: ignore[arg-type]
    resumed.train([spec.name])  # type: ignore[attr-defined]
    resumed.close()
    state = json.loads((tmp_path / "no-vae" / "progress.json").read_text())[spec.name]  # type: ignore[attr-defined]
    assert state["updates"] == 3 and state["done"] and state["trajectories"] == 2
    model, meta = checkpoint.load(tmp_path / "no-vae" / "model.safetensors", domain.sha256, TINY.cameras)
    assert model.pixels and meta["stages"] == ["close-right-drawer/closed"]
    assert not (tmp_path / "no-vae" / "data").exists(), "the fit collects nothing"
    shutil.copytree(source, tmp_path / "ember-copy")
    with pytest.raises(BadInput, match="began on the dataset of"):
        DatasetTrainer(cfg, tmp_path / "no-vae", tmp_path / "ember-copy", domain, skills)  # type: ignore[arg-type]
    with pytest.raises(BadInput, match="runs on EMBER's weights"):
        DatasetTrainer(cfg.model_copy(update={"method": "bee"}), tmp_path / "x", source, domain, skills)  # type: ignore[arg-type]
    with pytest.raises(BadInput, match="dataset_updates"):
        DatasetTrainer(cfg.model_copy(update={"dataset_updates": 0}), tmp_path / "x", source, domain, skills)  # type: ignore[arg-type]
    with pytest.raises(BadInput, match=r"no data/manifest\.jsonl"):
        DatasetTrainer(cfg, tmp_path / "x", tmp_path / "nowhere", domain, skills)  # type: ignore[arg-type]


def test_ember_refits_on_its_runs_dataset_vae_first_then_fresh_heads_and_resumes(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """``train --dataset`` with method ember: Eq. 1 on all of D from the run's VAE, then the heads."""
    from ember_tamp.learning import offline
    from ember_tamp.learning.offline import DatasetTrainer

    spec, domain, skills, source = _source_run(tmp_path, FROZEN)
    before, _ = checkpoint.load(source / "model.safetensors")
    manifest = (source / "data" / "manifest.jsonl").read_text()

    monkeypatch.setattr(offline, "VAE_CHUNK", 1)
    cfg = FROZEN.model_copy(update={"dataset_vae_updates": 2, "dataset_updates": 2, "dataset_vae_batch": 3})
    fit = DatasetTrainer(cfg, tmp_path / "refit", source, domain, skills)  # type: ignore[arg-type]

    def stop_in_the_vae(event: dict[str, object]) -> None:
        if event.get("phase") == "vae":
            raise Stop

    with pytest.raises(Stop):
        fit.train([spec.name], on_event=stop_in_the_vae)  # type: ignore[attr-defined]
    fit.close()
    phases: list[object] = []
    resumed = DatasetTrainer(cfg, tmp_path / "refit", source, domain, skills)  # type: ignore[arg-type]
    resumed.train([spec.name], on_event=lambda e: phases.append(e.get("phase", e.get("skill"))))  # type: ignore[attr-defined]
    resumed.close()
    assert phases == ["vae", spec.name], "the refit resumed after its first VAE update, then fitted the skill"  # type: ignore[attr-defined]
    progress = json.loads((tmp_path / "refit" / "progress.json").read_text())
    assert progress["_latent"]["updates"] == 2 and progress[spec.name]["updates"] == 2  # type: ignore[attr-defined]
    model, meta = checkpoint.load(tmp_path / "refit" / "model.safetensors", domain.sha256, FROZEN.cameras)
    assert not model.pixels and meta["stages"] == [f"{spec.name}/closed"]  # type: ignore[attr-defined]
    moved = [
        not torch.equal(a, b)
        for a, b in zip(model.f_enc.state_dict().values(), before.f_enc.state_dict().values(), strict=True)
    ]
    assert any(moved), "Eq. 1 refitted the run's encoder"
    assert not any(p.requires_grad for p in resumed.model.f_enc.parameters()), "the heads learn on a frozen latent"
    assert (source / "data" / "manifest.jsonl").read_text() == manifest
    assert not (tmp_path / "refit" / "data").exists(), "the refit collects nothing"
    with pytest.raises(BadInput, match="differs from this configuration in z_dim"):
        DatasetTrainer(cfg.model_copy(update={"z_dim": 4}), tmp_path / "x", source, domain, skills)  # type: ignore[arg-type]
    with pytest.raises(BadInput, match="frozen latent"):
        DatasetTrainer(TINY.model_copy(update={"dataset_updates": 2}), tmp_path / "y", source, domain, skills)  # type: ignore[arg-type]


def test_mpc_rolls_a_skills_own_dynamics_where_it_has_one() -> None:
    model = EmberModel(TINY)
    for stage in ("a/s", "b/s"):
        model.add_stage(stage)
    model.set_dynamics("a", model.f_T)
    rolled: list[str] = []
    for name, f_T in (("own", model.f_T_own["a"]), ("shared", model.f_T)):
        f_T.register_forward_hook(lambda *_, name=name: rolled.append(name))  # type: ignore[misc]
    z = torch.zeros(1, TINY.z_dim)
    select_action(model, z, "a/s", TINY.mpc, ActionSpace())
    assert set(rolled) == {"own"}
    rolled.clear()
    select_action(model, z, "b/s", TINY.mpc, ActionSpace())
    assert set(rolled) == {"shared"}


def _export(run: Path, out: Path, *args: str) -> Any:
    """``ember-tamp export --run RUN --out OUT --fp32 ARGS...`` through the CLI."""
    from typer.testing import CliRunner

    from ember_tamp.cli import app

    return CliRunner().invoke(app, ["export", "--run", str(run), "--out", str(out), "--fp32", *args])


def _same(a: torch.nn.Module, b: torch.nn.Module) -> bool:
    """Whether two modules hold exactly the same parameters and buffers."""
    return all(torch.equal(x, y) for x, y in zip(a.state_dict().values(), b.state_dict().values(), strict=True))


def test_export_grafts_one_skills_heads_from_a_run_on_the_same_encoder(tmp_path: Path) -> None:
    """``export --skills-from RUN:SKILL``: that skill's heads (all of its stages, a new one
    included) and RUN's f_T as that skill's own, the rest of the model and every other skill's
    heads the base's; a donor on another encoder, or without the skill, is refused with exit 2."""

    sha = load_domain(DOMAIN).sha256
    torch.manual_seed(0)
    base = EmberModel(TINY)
    for stage in ("open-left-drawer/at-handle", "open-left-drawer/opened", "close-left-drawer/closed"):
        base.add_stage(stage)
    donor = EmberModel(TINY)  # fresh heads and f_T, base's encoder
    donor.f_enc.load_state_dict(base.f_enc.state_dict())
    for stage in ("open-left-drawer/at-handle", "open-left-drawer/pulled", "open-left-drawer/opened"):
        donor.add_stage(stage)
    stranger = EmberModel(TINY)  # another encoder
    stranger.add_stage("open-left-drawer/opened")
    for name, model in (("base", base), ("donor", donor), ("stranger", stranger)):
        (tmp_path / name).mkdir()
        checkpoint.save(model, tmp_path / name / "model.safetensors", sha)
    progress = {"open-left-drawer": {"trajectories": 7, "seconds": 1.0, "done": True, "classifier": [], "truth": []}}
    (tmp_path / "donor" / "progress.json").write_text(json.dumps(progress))
    out = tmp_path / "merged.safetensors"

    export = functools.partial(_export, tmp_path / "base", out)

    stale = out.with_suffix(".calibration.json")  # fitted for the weights the export replaces
    stale.write_text("{}")
    result = export("--skills-from", f"{tmp_path / 'donor'}:open-left-drawer")
    assert result.exit_code == 0, result.output
    assert not stale.exists() and "fit it again" in result.output
    merged, meta = checkpoint.load(out, sha)
    assert sorted(merged.stages) == sorted(
        ["close-left-drawer/closed", "open-left-drawer/at-handle", "open-left-drawer/pulled", "open-left-drawer/opened"]
    )
    assert meta["training"]["open-left-drawer"] == {
        "trajectories": 7,
        "seconds": 1.0,
        "done": True,
        "run": str(tmp_path / "donor"),
    }

    assert _same(merged.Q("open-left-drawer/pulled"), donor.Q("open-left-drawer/pulled"))
    assert _same(merged.R("open-left-drawer/opened"), donor.R("open-left-drawer/opened"))
    assert not _same(merged.R("open-left-drawer/opened"), base.R("open-left-drawer/opened"))
    assert _same(merged.R("close-left-drawer/closed"), base.R("close-left-drawer/closed"))
    assert _same(merged.f_T, base.f_T) and _same(merged.f_enc, base.f_enc)
    assert _same(merged.dynamics("open-left-drawer/opened"), donor.f_T) and not _same(donor.f_T, base.f_T)
    assert merged.dynamics("close-left-drawer/closed") is merged.f_T and merged.own_dynamics == ["open-left-drawer"]

    result = export("--skills-from", f"{tmp_path / 'stranger'}:open-left-drawer")
    assert result.exit_code == 2 and "another encoder" in result.output
    result = export("--skills-from", f"{tmp_path / 'donor'}:close-left-drawer")
    assert result.exit_code == 2 and "no heads for skill 'close-left-drawer'" in result.output
    result = export("--skills-from", "open-left-drawer")
    assert result.exit_code == 2 and "expected --skills-from RUN:SKILL" in result.output


def test_a_grafted_skill_brings_its_own_colour_cue_and_acts_as_in_its_run(tmp_path: Path) -> None:
    """A skill trained with ``cue: rare-colour`` on the base's encoder, grafted into weights without
    a cue: only its heads and f_T read the cue (its own), and it chooses and grounds as it did in its
    run; every other skill reads z as before. Saved and loaded, it is the same."""
    from ember_tamp.grounding.grounder import Grounder
    from ember_tamp.grounding.registry import Binding

    sha = load_domain(DOMAIN).sha256
    torch.manual_seed(0)
    base = EmberModel(FROZEN)
    for stage in ("grasp-from-desk/grasped", "close-left-drawer/closed"):
        base.add_stage(stage)
    donor = EmberModel(FROZEN.model_copy(update={"cue": "rare-colour"}))
    donor.f_enc.load_state_dict(base.f_enc.state_dict())
    frames = np.random.default_rng(0).integers(0, 255, (8, len(TINY.cameras), 64, 64, 3), dtype=np.uint8)
    assert donor.cue is not None
    donor.cue.fit(frames)
    for stage in ("grasp-from-desk/around-object", "grasp-from-desk/grasped"):
        donor.add_stage(stage)
    merged = checkpoint.graft(base, donor, ["grasp-from-desk"], tmp_path)
    checkpoint.save(merged, tmp_path / "merged.safetensors", sha)
    loaded, _ = checkpoint.load(tmp_path / "merged.safetensors", sha)
    obs = frames[:3]
    for model in (merged, loaded):
        assert model.cue is None and model.own_cues == ["grasp-from-desk"] and model.own_dynamics == ["grasp-from-desk"]
        assert torch.equal(model.encode(obs, "grasp-from-desk"), donor.encode(obs))
        assert torch.equal(model.encode(obs, "close-left-drawer"), base.encode(obs))
        stages = ["grasp-from-desk/grasped", "close-left-drawer/closed"]
        z = model.latents(obs, stages)
        assert torch.equal(model.R(stages[0])(z[stages[0]]), donor.R(stages[0])(donor.encode(obs)))
        assert torch.equal(model.R(stages[1])(z[stages[1]]), base.R(stages[1])(base.encode(obs)))
        grounder = Grounder(model, [Binding("(holding ?o)", (stages[0],))])
        assert torch.equal(grounder.logits(obs)[stages[0]], donor.R(stages[0])(donor.encode(obs)))
        for skill, reference in (("grasp-from-desk", donor), ("close-left-drawer", base)):
            ours, theirs = (EmberPolicy(m, m.stages_of(skill), TINY, SPACE, seed=3) for m in (model, reference))
            assert np.array_equal(ours.act(obs[0]), theirs.act(obs[0])), skill
    cued = EmberModel(FROZEN.model_copy(update={"cue": "rare-colour"}))
    cued.f_enc.load_state_dict(base.f_enc.state_dict())
    with pytest.raises(BadInput, match="read no colour cue"):
        checkpoint.graft(cued, base, ["close-left-drawer"], tmp_path)
    from ember_tamp.learning.trainer import adopt_pretraining

    with pytest.raises(BadInput, match="its own colour cue"):  # its cue and heads go on from its own run
        adopt_pretraining(
            tmp_path / "merged.safetensors", tmp_path / "run", FROZEN, load_domain(DOMAIN), "grasp-from-desk"
        )


def test_export_grafts_into_exported_weights_keeping_their_training_record(tmp_path: Path) -> None:
    """``export --run WEIGHTS.safetensors --skills-from RUN:SKILL``: the base is shipped weights (no
    run directory); their training record is kept, the grafted skill's entry is the donor's."""
    from typer.testing import CliRunner

    from ember_tamp.cli import app

    sha = load_domain(DOMAIN).sha256
    torch.manual_seed(0)
    base = EmberModel(TINY)
    for stage in ("open-left-drawer/opened", "close-left-drawer/closed"):
        base.add_stage(stage)
    donor = EmberModel(TINY)
    donor.f_enc.load_state_dict(base.f_enc.state_dict())
    donor.add_stage("open-left-drawer/opened")
    shipped = tmp_path / "shipped.safetensors"
    record = {
        "_pretrain": {"updates": 3, "trajectories": 4},
        "close-left-drawer": {"trajectories": 5, "done": True},
        "open-left-drawer": {"trajectories": 6, "done": True},
    }
    skills = {"close-left-drawer": {"trajectories": 5, "done": True}}
    checkpoint.save(base, shipped, sha, {"skills": skills, "training": record}, half=True, shipping=True)
    (tmp_path / "donor").mkdir()
    checkpoint.save(donor, tmp_path / "donor" / "model.safetensors", sha)
    progress = {"open-left-drawer": {"trajectories": 7, "seconds": 1.0, "done": True, "classifier": [], "truth": []}}
    (tmp_path / "donor" / "progress.json").write_text(json.dumps(progress))
    out = tmp_path / "merged.safetensors"
    donor_skill = f"{tmp_path / 'donor'}:open-left-drawer"
    result = CliRunner().invoke(app, ["export", "--run", str(shipped), "--out", str(out), "--skills-from", donor_skill])
    assert result.exit_code == 0, result.output
    merged, meta = checkpoint.load(out, sha)
    as_shipped, _ = checkpoint.load(shipped, sha)
    assert meta["training"]["_pretrain"] == record["_pretrain"]
    assert meta["training"]["close-left-drawer"] == record["close-left-drawer"]
    assert meta["training"]["open-left-drawer"]["trajectories"] == 7
    assert meta["training"]["open-left-drawer"]["run"] == str(tmp_path / "donor")
    assert meta["skills"]["close-left-drawer"] == skills["close-left-drawer"]
    for k, v in merged.R("close-left-drawer/closed").state_dict().items():
        assert torch.equal(v, as_shipped.R("close-left-drawer/closed").state_dict()[k]), k
    for k, v in merged.R("open-left-drawer/opened").state_dict().items():
        assert torch.equal(v, donor.R("open-left-drawer/opened").state_dict()[k].half().float()), k
    assert merged.own_dynamics == ["open-left-drawer"]
    # Exported weights as the donor: the skill's record comes from theirs, naming the run it was trained in.
    again = tmp_path / "again.safetensors"
    result = CliRunner().invoke(
        app, ["export", "--run", str(shipped), "--out", str(again), "--skills-from", f"{out}:open-left-drawer"]
    )
    assert result.exit_code == 0, result.output
    assert checkpoint.read_metadata(again)["training"]["open-left-drawer"] == meta["training"]["open-left-drawer"]
    result = CliRunner().invoke(app, ["export", "--run", str(tmp_path / "typo.safetensors"), "--out", str(out)])
    assert result.exit_code == 2 and "no such weights file" in result.output


def test_export_takes_only_the_named_classifiers_from_another_draw(tmp_path: Path) -> None:
    """``export --classifiers-from SOURCE:STAGE``: that stage's f_R is SOURCE's (exported weights
    or a run); its Q-function, value, f_T and the skill's other stages stay the base's, and the
    policy's belief follows the new classifier. A whole skill's name takes all of its stages. A
    stage SOURCE lacks, another encoder or a bad spec is refused with exit 2."""

    sha = load_domain(DOMAIN).sha256
    torch.manual_seed(0)
    stages = ["place-in-left-drawer/over-left-drawer", "place-in-left-drawer/placed"]
    base = EmberModel(TINY)
    for stage in [*stages, "close-left-drawer/closed"]:
        base.add_stage(stage)
    donor = EmberModel(TINY)  # other heads on the base's encoder
    donor.f_enc.load_state_dict(base.f_enc.state_dict())
    for stage in stages:
        donor.add_stage(stage)
    with torch.no_grad():  # the donor's last classifier fires everywhere, the base's nowhere
        donor.R(stages[1]).net[-1].bias.fill_(50.0)
        base.R(stages[1]).net[-1].bias.fill_(-50.0)
    stranger = EmberModel(TINY)
    stranger.add_stage(stages[1])
    (tmp_path / "base").mkdir()
    checkpoint.save(base, tmp_path / "base" / "model.safetensors", sha)
    record = {"training": {"place-in-left-drawer": {"run": "runs/a"}}}
    checkpoint.save(donor, tmp_path / "donor.safetensors", sha, record)
    checkpoint.save(stranger, tmp_path / "stranger.safetensors", sha)
    out = tmp_path / "merged.safetensors"

    export = functools.partial(_export, tmp_path / "base", out)

    result = export("--classifiers-from", f"{tmp_path / 'donor.safetensors'}:{stages[1]}")
    assert result.exit_code == 0, result.output
    merged, meta = checkpoint.load(out, sha)

    assert _same(merged.R(stages[1]), donor.R(stages[1])) and not _same(merged.R(stages[1]), base.R(stages[1]))
    assert _same(merged.R(stages[0]), base.R(stages[0])) and _same(merged.Q(stages[1]), base.Q(stages[1]))
    assert _same(merged.V(stages[1]), base.V(stages[1])) and _same(merged.f_T, base.f_T)
    assert merged.own_dynamics == [] and sorted(merged.stages) == sorted(base.stages)
    # exported weights name the run their classifier was trained in, from their own record
    assert meta["training"]["place-in-left-drawer"]["classifiers_from"] == {"placed": "runs/a"}
    again = tmp_path / "again.safetensors"  # taken from weights that took it: its run, not theirs
    assert _export(out, again, "--classifiers-from", f"{out}:{stages[1]}").exit_code == 0
    assert checkpoint.read_metadata(again)["training"]["place-in-left-drawer"]["classifiers_from"] == {
        "placed": "runs/a"
    }
    obs = np.zeros((len(TINY.cameras), 64, 64, 3), np.uint8)
    for model, believes in ((base, False), (merged, True)):
        policy = EmberPolicy(model, stages, TINY, SPACE, seed=1)
        policy.observe(obs)
        assert (policy.probs[1] > 0.5) is believes

    result = export("--classifiers-from", f"{tmp_path / 'donor.safetensors'}:place-in-left-drawer")
    assert result.exit_code == 0, result.output
    merged, meta = checkpoint.load(out, sha)
    assert all(_same(merged.R(s), donor.R(s)) for s in stages) and _same(merged.Q(stages[0]), base.Q(stages[0]))
    assert set(meta["training"]["place-in-left-drawer"]["classifiers_from"]) == {"over-left-drawer", "placed"}

    result = export("--classifiers-from", f"{tmp_path / 'donor.safetensors'}:close-left-drawer/closed")
    assert result.exit_code == 2 and "no classifier for 'close-left-drawer/closed' here" in result.output
    result = export("--classifiers-from", f"{tmp_path / 'donor.safetensors'}:open-cabinet")
    assert result.exit_code == 2 and "no skill 'open-cabinet'" in result.output
    result = export("--classifiers-from", f"{tmp_path / 'stranger.safetensors'}:{stages[1]}")
    assert result.exit_code == 2 and "another encoder" in result.output
    result = export("--classifiers-from", f"{tmp_path / 'typo.safetensors'}:{stages[1]}")
    assert result.exit_code == 2 and "no such weights file" in result.output
    result = export("--classifiers-from", stages[1])
    assert result.exit_code == 2 and "expected --classifiers-from RUN:STAGE" in result.output


def test_gripper_keep_makes_sampled_gripper_commands_persist() -> None:
    """keep = 0 is the paper's uniform sampling, draw for draw; keep = 1 repeats the executed command."""
    g = lambda: torch.Generator().manual_seed(5)  # noqa: E731
    assert torch.equal(SPACE.sample_sequences(40, 3, 0.0, 1.0, g()), SPACE.sample(120, g()).view(40, 3, 5))
    assert torch.all(SPACE.sample_sequences(40, 3, 1.0, 0.0, g())[..., 4] == 0.0)
    seqs = SPACE.sample_sequences(4000, 5, 0.8, 1.0, g())
    assert abs(float(seqs[:, 0, 4].mean()) - 0.9) < 0.03, "kept with p 0.8, else a fair coin: 0.9 closed"
    assert abs(float((seqs[:, 1:, 4] == seqs[:, :-1, 4]).float().mean()) - 0.9) < 0.02
    assert torch.equal(seqs[..., :4], SPACE.sample(20000, g()).view(4000, 5, 5)[..., :4]), "only the gripper changes"
    # The policy feeds back what it executed, MPC's choices and exploration's random actions alike.
    cfg = TINY.model_copy(update={"mpc": TINY.mpc.model_copy(update={"gripper_keep": 1.0}), "epsilon": 0.5})
    model = EmberModel(cfg)
    model.add_stage("open-cabinet/opened")
    policy = EmberPolicy(model, ["open-cabinet/opened"], cfg, SPACE, seed=2, explore=True)
    obs = np.zeros((2, 64, 64, 3), np.uint8)
    grips = [float(policy.act(obs)[4]) for _ in range(12)]
    assert len(set(grips)) == 1, grips
    # Told the robot's gripper command as the skill begins, the very first action keeps it too.
    for start in (0.0, 1.0):
        held = EmberPolicy(model, ["open-cabinet/opened"], cfg, SPACE, seed=3, explore=True, grip=start)
        assert {float(held.act(obs)[4]) for _ in range(6)} == {start}
        held.reset(1.0 - start)
        assert float(held.act(obs)[4]) == 1.0 - start


def test_random_reference_samples_the_gripper_as_the_skills_mpc_does() -> None:
    """`random` with a skill's gripper_keep continues from the robot's command; keep 0 is ActionSpace.sample."""
    from ember_tamp.evaluation import run_random
    from ember_tamp.learning.trainer import skill_config

    class Recorder:
        def __init__(self, gripper: float) -> None:
            self.gripper, self.actions = gripper, []

        def step(self, a: np.ndarray) -> None:
            self.actions.append(a)

    seed = [0, 3, 1]
    plain, held = Recorder(1.0), Recorder(1.0)
    run_random(plain, 30, seed)
    run_random(held, 30, seed, keep=1.0)
    generator = torch.Generator().manual_seed(int(np.random.default_rng(seed).integers(2**31)))
    assert np.array_equal(np.stack(plain.actions), SPACE.sample(30, generator).numpy()), "draw for draw as before"
    assert {float(a[4]) for a in held.actions} == {1.0}, "the item stays held"
    assert np.array_equal(np.stack(held.actions)[:, :4], np.stack(plain.actions)[:, :4]), "only the gripper changes"
    # What `random` keeps with for a skill: its own gripper_keep, a command line's over it, else 0.
    plain_spec = find_skill("grasp-from-desk").model_copy(update={"mpc": {}})
    spec = plain_spec.model_copy(update={"mpc": {"gripper_keep": 0.97}})
    keep = lambda sp, mpc: skill_config(sp, LearnerConfig(), mpc).mpc.gripper_keep  # noqa: E731
    assert keep(spec, None) == 0.97 and keep(spec, {"gripper_keep": 0.5}) == 0.5
    assert keep(plain_spec, None) == 0.0 and keep(plain_spec, {"gripper_keep": 0.5}) == 0.5


def test_per_camera_encoder_reads_each_camera_through_one_trunk() -> None:
    """encoder: per-camera: one conv trunk per camera image, features concatenated; stacked stays the default."""
    assert LearnerConfig().encoder == "stacked"
    cfg = TINY.model_copy(update={"encoder": "per-camera"})
    model = EmberModel(cfg)
    assert model.f_enc.conv[0].in_channels == 3 and EmberModel(TINY).f_enc.conv[0].in_channels == 6
    obs = np.random.default_rng(0).integers(0, 255, (3, 2, 64, 64, 3), dtype=np.uint8)
    assert model.encode(obs).shape == (3, cfg.z_dim)
    x = to_input(obs)
    one = model.f_enc.conv(x[:1, 3:])  # the second camera alone through the trunk
    both = model.f_enc.conv(x[:1].reshape(2, 3, 64, 64))
    assert torch.allclose(both[1], one[0]), "a camera's features depend on its own image only"


def test_gripper_steps_one_holds_each_candidates_command_and_exploration_keeps_it() -> None:
    """gripper_steps = one: a candidate's L steps share its first command; only MPC changes the gripper."""
    g = lambda: torch.Generator().manual_seed(3)  # noqa: E731
    held, free = (
        SPACE.sample_sequences(600, 5, 0.0, None, g(), hold=True),
        SPACE.sample_sequences(600, 5, 0.0, None, g()),
    )
    assert torch.equal(held[..., :4], free[..., :4]) and torch.equal(held[:, 0], free[:, 0]), "the motions as before"
    assert torch.all(held[..., 4] == held[:, :1, 4])
    assert 0.4 < float(held[:, 0, 4].mean()) < 0.6, "the first command still a fair coin"
    kept = SPACE.sample_sequences(600, 5, 0.8, 1.0, g(), hold=True)
    assert torch.all(kept[..., 4] == kept[:, :1, 4]) and float(kept[:, 0, 4].mean()) > 0.85, "keep, then hold"
    cfg = TINY.model_copy(update={"mpc": TINY.mpc.model_copy(update={"gripper_steps": "one"}), "epsilon": 1.0})
    model = EmberModel(cfg)
    model.add_stage("open-cabinet/opened")
    policy = EmberPolicy(model, ["open-cabinet/opened"], cfg, SPACE, seed=2, explore=True)
    obs = np.zeros((2, 64, 64, 3), np.uint8)
    actions = [policy.act(obs) for _ in range(12)]
    assert len({float(a[4]) for a in actions}) == 1, "random actions keep the last command"
    assert len({float(a[0]) for a in actions}) == 12, "and move at random"


def test_motion_hold_makes_a_share_of_the_candidates_straight_lines() -> None:
    """motion_hold = 0 is the paper's sampling draw for draw; the held share repeats its first motion."""
    from ember_tamp.learning.config import mpc_option

    g = lambda: torch.Generator().manual_seed(4)  # noqa: E731
    free = SPACE.sample_sequences(100, 5, 0.8, 1.0, g())
    assert torch.equal(SPACE.sample_sequences(100, 5, 0.8, 1.0, g(), motion_hold=0.0), free)
    half = SPACE.sample_sequences(100, 5, 0.8, 1.0, g(), motion_hold=0.5)
    assert torch.all(half[:50, :, :4] == half[:50, :1, :4]), "the first half move in straight lines"
    assert torch.equal(half[:, 0], free[:, 0]) and torch.equal(half[50:], free[50:]), "from the same draws"
    assert torch.equal(half[..., 4], free[..., 4]), "the gripper commands as sampled"
    assert not torch.any(torch.all(free[:, :, :4] == free[:, :1, :4], dim=(1, 2))), "today's are not"
    # Eq. 5 rolls f_T through the held candidates: the one it executes comes first among them.
    rolled: list[torch.Tensor] = []

    class Spy(ActionSpace):
        def sample_sequences(self, *args: Any, **kwargs: Any) -> torch.Tensor:
            rolled.append(seqs := super().sample_sequences(*args, **kwargs))
            return seqs

    cfg = TINY.mpc.model_copy(update={"motion_hold": 1.0, "fast": True})
    model = EmberModel(TINY)
    model.add_stage("open-cabinet/opened")
    chosen = select_action(model, torch.zeros(1, TINY.z_dim), "open-cabinet/opened", cfg, Spy(), generator=g())
    assert torch.all(rolled[0][..., :4] == rolled[0][:, :1, :4]) and any(torch.equal(chosen, c[0]) for c in rolled[0])
    assert mpc_option("fast,motion_hold=0.5") == {"fast": True, "motion_hold": 0.5}


def test_a_fixed_wrist_samples_no_rotation_anywhere() -> None:
    """wrist: fixed zeroes every sampled rotation (candidates, Q's maximisation, exploration), nothing else."""
    g = lambda: torch.Generator().manual_seed(6)  # noqa: E731
    free, fixed = (
        SPACE.sample_sequences(50, 5, 0.5, 1.0, g()),
        SPACE.sample_sequences(50, 5, 0.5, 1.0, g(), fixed_wrist=True),
    )
    assert torch.all(fixed[..., 3] == 0) and torch.all(free[..., 3] != 0)
    assert torch.equal(fixed[..., [0, 1, 2, 4]], free[..., [0, 1, 2, 4]]), "the other draws as before"
    model = EmberModel(TINY)
    model.add_stage("open-cabinet/opened")
    z = torch.zeros(1, TINY.z_dim)
    for method, fast in (("ember", True), ("ember", False), ("ember-no-dynamics", False), ("bee", False)):
        cfg = TINY.mpc.model_copy(update={"wrist": "fixed", "fast": fast})
        gen = g()
        for _ in range(3):
            assert float(select_action(model, z, "open-cabinet/opened", cfg, SPACE, method, gen)[3]) == 0.0, method
    # The inner maximisation over m1 (not fast): every action Q scores has the wrist still.
    scored: list[torch.Tensor] = []
    q = model.Q("open-cabinet/opened")
    model.f_Q[next(iter(model.f_Q.keys()))] = Recorder(q, scored)  # type: ignore[index]
    inner = {}
    for wrist in ("fixed", "free"):
        cfg_q = TINY.mpc.model_copy(update={"wrist": wrist, "fast": False})
        select_action(model, z, "open-cabinet/opened", cfg_q, SPACE, "ember", g())
        inner[wrist] = next(a for a in scored if a.shape[:2] == (cfg_q.m0, cfg_q.m1))
        scored.clear()
    assert torch.all(inner["fixed"][..., 3] == 0) and torch.any(inner["free"][..., 3] != 0)
    cfg = TINY.model_copy(update={"mpc": TINY.mpc.model_copy(update={"wrist": "fixed"}), "epsilon": 0.5})
    policy = EmberPolicy(model, ["open-cabinet/opened"], cfg, SPACE, seed=2, explore=True)
    obs = np.zeros((2, 64, 64, 3), np.uint8)
    assert {float(policy.act(obs)[3]) for _ in range(12)} == {0.0}


class Recorder(torch.nn.Module):
    """A Q head that keeps the (normalised) actions it was asked to score."""

    def __init__(self, head: torch.nn.Module, into: list[torch.Tensor]) -> None:
        super().__init__()
        self.head, self.into = head, into

    def forward(self, z: torch.Tensor, a: torch.Tensor) -> torch.Tensor:
        self.into.append(a)
        return self.head(z, a)


def test_the_mpc_option_reads_a_mode_and_settings() -> None:
    """`eval skills --mpc`: paper or fast, and name=value settings, later over earlier, checked by MPCConfig."""
    from ember_tamp.learning.config import PAPER_SEARCH, mpc_option

    assert mpc_option("paper") == PAPER_SEARCH == {"fast": False, "m0": 150, "m1": 200, "L": 5}
    assert mpc_option("fast") == {"fast": True}
    assert mpc_option("paper, L=2,m0=300") == {"fast": False, "m0": 300, "m1": 200, "L": 2}
    assert mpc_option("gripper_keep=0.5,stop_in_order=true") == {"gripper_keep": 0.5, "stop_in_order": True}
    for bad, said in [
        ("slow", "--mpc: unknown MPC mode 'slow'"),
        ("horizon=2", "--mpc: unknown MPC setting 'horizon'"),
        ("l=2", "did you mean 'L'"),
        ("L=0", "--mpc: L='0': Input should be greater than or equal to 1"),
        ("fast,m0=many", "--mpc: m0='many'"),
        ("stage_rule=recheck,advance_frames=3", "--mpc: Value error, advance_frames counts frames"),
    ]:
        with pytest.raises(BadInput) as e:
            mpc_option(bad)
        assert said in str(e.value), (bad, str(e.value))


def test_a_skills_own_mpc_settings_apply_over_the_runs(tmp_path: Path) -> None:
    from ember_tamp.learning.config import mpc_option
    from ember_tamp.learning.trainer import skill_config
    from ember_tamp.skillspec import load_skill

    spec = find_skill("grasp-from-left-drawer")
    assert skill_config(spec, TINY).mpc.stage_rule == "recheck", "its YAML's setting"
    assert skill_config(spec.model_copy(update={"mpc": {}}), TINY) is TINY, "no settings of its own: the run's"
    tuned = spec.model_copy(update={"mpc": {"gripper_keep": 0.7, "m0": 9}})
    got = skill_config(tuned, TINY)
    assert (got.mpc.gripper_keep, got.mpc.m0, got.mpc.m1) == (0.7, 9, TINY.mpc.m1)
    over = skill_config(tuned, TINY, {"m0": 4, "fast": True})
    assert (over.mpc.gripper_keep, over.mpc.m0, over.mpc.fast) == (0.7, 4, True), "the command line's come last"
    with pytest.raises(BadInput, match="--mpc: skip_stages: 'at-handel' is not a stage"):
        skill_config(spec, TINY, mpc_option("skip_stages=at-handel"))
    short = spec.model_copy(update={"mpc": {"L": 2}})  # as skills/place-in-cabinet.yaml sets it
    assert skill_config(short, TINY, mpc_option("fast")).mpc.L == 2, "a mode keeps the skill's horizon"
    assert skill_config(short, TINY, mpc_option("paper")).mpc.L == 5, "the paper's search is the paper's"
    text = (spec.path.read_text() if spec.path else "").split("\nmpc:\n")[0] + "\n"  # its own block dropped
    for bad, said in [
        ("gripper_kep: 0.5", "did you mean 'gripper_keep'"),
        ("gripper_keep: 2", "less than or equal to 1"),
        ("skip_stages: [grasp]", "'grasp' is not a stage of grasp-from-left-drawer"),
        ("skip_stages: [grasped]", "is grasp-from-left-drawer's last stage, which cannot be skipped"),
    ]:
        path = tmp_path / "grasp-from-left-drawer.yaml"
        path.write_text(text + f"mpc:\n  {bad}\n")
        with pytest.raises(BadInput) as e:
            load_skill(path)
        assert said in str(e.value) and "grasp-from-left-drawer.yaml" in str(e.value)


def test_another_draw_redraws_the_skill_phase_on_the_same_pretraining(tmp_path: Path) -> None:
    from ember_tamp.learning.trainer import adopt_pretraining

    spec, domain, _ = _pretrained_source(tmp_path)
    actions = {}
    for draw in (0, 1):
        run, cfg = tmp_path / f"draw{draw}", FROZEN.model_copy(update={"draw": draw, "max_trajectories": 2})
        adopt_pretraining(tmp_path / "source", run, cfg, domain)
        trainer = Trainer(cfg, run, domain, {spec.name: spec})  # type: ignore[attr-defined, dict-item]
        trainer.train([spec.name])  # type: ignore[attr-defined]
        trainer.close()
        D = EpisodeStore(run / "data")
        assert np.array_equal(np.asarray(D.obs(1)), np.asarray(EpisodeStore(tmp_path / "source" / "data").obs(1)))
        actions[draw] = D.steps(len(D) - 1)["actions"]
    assert not np.array_equal(actions[0], actions[1]), "the skill's own trajectories are drawn anew"


def test_gripper_from_q_takes_the_command_q_prefers_at_z_t() -> None:
    """mpc.gripper = q: the best sequence's motion, with the gripper command Q^k(z_t, a) ranks higher."""
    cfg = TINY.model_copy(update={"z_dim": 2, "mpc": MPCConfig(m0=16, m1=4, L=2, fast=True)})
    model = EmberModel(cfg)
    stage = "toy/goal"
    model.add_stage(stage)

    class Closing(torch.nn.Module):  # Q rewards a closed gripper (the normalised gripper is +1 closed)
        def forward(self, x: torch.Tensor) -> torch.Tensor:
            return x[..., -1:]

    model.Q(stage).net = Closing()  # type: ignore[assignment]
    for i in range(6):
        plain = select_action(
            model, torch.zeros(1, 2), stage, cfg.mpc, SPACE, generator=torch.Generator().manual_seed(i)
        )
        mpc = cfg.mpc.model_copy(update={"gripper": "q"})
        chosen = select_action(model, torch.zeros(1, 2), stage, mpc, SPACE, generator=torch.Generator().manual_seed(i))
        assert float(chosen[4]) == 1.0 and torch.equal(chosen[:4], plain[:4]), "only the gripper is Q's"


def _two_on_one_encoder(stage: str, **cfg: Any) -> tuple[EmberModel, EmberModel]:
    """A base and a donor for ``stage`` sharing one encoder, their heads and f_T apart."""
    torch.manual_seed(0)
    base = EmberModel(TINY.model_copy(update=cfg))
    base.add_stage(stage)
    donor = EmberModel(TINY.model_copy(update=cfg))
    donor.f_enc.load_state_dict(base.f_enc.state_dict())
    donor.add_stage(stage)
    return base, donor


def test_ensemble_members_act_on_their_mean_classifier_and_mean_eq5_score(tmp_path: Path) -> None:
    """``export --members-from RUN:SKILL``: the donor's heads and f_T join the skill's own; a stage's
    success probability is the members' mean, and Eq. 5 takes the candidate with the best mean score,
    each member rolling its own f_T. Another skill's heads, or another encoder, are refused (exit 2);
    replacing the skill (``--skills-from``) drops its members."""

    sha, stage = load_domain(DOMAIN).sha256, "close-left-drawer/closed"
    base, donor = _two_on_one_encoder(stage)
    for name, model in (("base", base), ("donor", donor)):
        (tmp_path / name).mkdir()
        checkpoint.save(model, tmp_path / name / "model.safetensors", sha)
    out = tmp_path / "ensemble.safetensors"

    export = functools.partial(_export, tmp_path / "base", out)

    result = export("--members-from", f"{tmp_path / 'donor'}:close-left-drawer")
    assert result.exit_code == 0, result.output
    both, meta = checkpoint.load(out, sha)
    assert both.members(stage) == [stage, "close-left-drawer~1/closed"]
    assert meta["training"]["close-left-drawer"]["members"][0]["run"] == str(tmp_path / "donor")
    z = torch.randn(5, TINY.z_dim)
    mean = (base.success_prob(z, stage) + donor.success_prob(z, stage)) / 2
    assert torch.allclose(both.success_prob(z, stage), mean, atol=1e-6)
    from ember_tamp.grounding.grounder import Grounder
    from ember_tamp.grounding.registry import Binding

    obs = np.random.default_rng(1).integers(0, 255, (4, len(TINY.cameras), 64, 64, 3), dtype=np.uint8)
    z_obs = both.encode(obs)
    grounded = Grounder(both, [Binding("(closed left-drawer)", (stage,))]).logits(obs)[stage]  # --stages reads it too
    mean = (base.success_prob(z_obs, stage) + donor.success_prob(z_obs, stage)) / 2
    assert torch.allclose(torch.sigmoid(grounded), mean, atol=1e-6)

    mpc = TINY.mpc.model_copy(update={"fast": True, "m0": 32})
    z1 = torch.randn(1, TINY.z_dim)
    chosen = select_action(both, z1, stage, mpc, SPACE, generator=torch.Generator().manual_seed(3))
    seqs = SPACE.sample_sequences(32, mpc.L, 0.0, None, torch.Generator().manual_seed(3))  # the same draws
    a = SPACE.normalize(seqs)
    score = sum(m.V(stage)(m.f_T.rollout(z1.expand(32, -1), a)[:, -1]) for m in (base, donor))
    assert torch.equal(chosen, seqs[int(score.argmax()), 0])
    alone = select_action(base, z1, stage, mpc, SPACE, generator=torch.Generator().manual_seed(3))
    twin = checkpoint.add_members(base, copy.deepcopy(base), ["close-left-drawer"], tmp_path)
    assert torch.equal(select_action(twin, z1, stage, mpc, SPACE, generator=torch.Generator().manual_seed(3)), alone)

    other = EmberModel(TINY)
    other.f_enc.load_state_dict(base.f_enc.state_dict())
    other.add_stage("close-left-drawer/shut")
    (tmp_path / "other").mkdir()
    checkpoint.save(other, tmp_path / "other" / "model.safetensors", sha)
    result = export("--members-from", f"{tmp_path / 'other'}:close-left-drawer")
    assert result.exit_code == 2 and "a member must train close-left-drawer's stages (closed)" in result.output
    replaced = checkpoint.graft(both, donor, ["close-left-drawer"], tmp_path)
    assert replaced.members(stage) == [stage] and replaced.own_dynamics == ["close-left-drawer"]


def test_the_gripper_memory_joins_q_and_v_and_moves_eq5_by_a_candidates_own_command(tmp_path: Path) -> None:
    """``grip_memory``: Q and V read z and the gripper command last executed, the classifier z alone;
    in Eq. 5 a candidate's predicted z_{t+L} carries its own last command; a grafted skill keeps it."""
    with pytest.raises(ValueError, match="grip_memory needs schedule: frozen-latent"):
        LearnerConfig(grip_memory=True)
    stage = "toy/goal"
    cfg = FROZEN.model_copy(update={"grip_memory": True, "mpc": MPCConfig(m0=16, m1=4, L=1, fast=True)})
    model = EmberModel(cfg)
    model.add_stage(stage)
    z = torch.randn(3, cfg.z_dim)
    with_memory = model.with_memory(z, stage, 1.0)
    assert with_memory.shape == (3, cfg.z_dim + 1) and torch.equal(with_memory[:, -1], torch.ones(3))
    # The classifier reads z alone: the memory moves nothing (to the bit), and z cut out of the wider
    # latent reads as z (to rounding: a strided slice may take another matmul path).
    assert torch.equal(
        model.success_prob(with_memory, stage), model.success_prob(model.with_memory(z, stage, 0.0), stage)
    )
    torch.testing.assert_close(model.success_prob(with_memory, stage), model.success_prob(z, stage), rtol=0, atol=1e-6)
    model.Q(stage)(with_memory, torch.zeros(3, 5))  # Q and V read the wider latent
    model.V(stage)(with_memory)

    class Shut(torch.nn.Module):  # a value that is the memory: +1 with the gripper shut
        def forward(self, x: torch.Tensor) -> torch.Tensor:
            return x[..., -1:]

    model.V(stage).net = Shut()  # type: ignore[assignment]
    for i in range(6):
        chosen = select_action(model, z[:1], stage, cfg.mpc, SPACE, generator=torch.Generator().manual_seed(i))
        assert float(chosen[4]) == 1.0, "the candidate ending shut scores highest"

    sha = load_domain(DOMAIN).sha256
    base, donor = _two_on_one_encoder("close-left-drawer/closed")
    remembering = EmberModel(cfg)
    remembering.f_enc.load_state_dict(base.f_enc.state_dict())
    remembering.add_stage("close-left-drawer/closed")
    merged = checkpoint.graft(base, remembering, ["close-left-drawer"], tmp_path)
    checkpoint.save(merged, tmp_path / "merged.safetensors", sha, half=True, shipping=True)
    loaded, _ = checkpoint.load(tmp_path / "merged.safetensors", sha)
    assert loaded.memory == {"close-left-drawer"} and loaded.reads_memory("close-left-drawer/closed")
    assert loaded.V("close-left-drawer/closed").net[0].in_features == cfg.z_dim + 1
    with pytest.raises(BadInput, match="reads the gripper memory here"):
        checkpoint.add_members(loaded, donor, ["close-left-drawer"], tmp_path)


def test_a_run_with_the_gripper_memory_caches_each_frames_last_command(tmp_path: Path) -> None:
    """The cached latents carry, per frame, the command executed before it: the episode's first from
    its record (the robot's command as the skill began), then each action's; f_T is fitted on z
    alone, and the frames a person labels join the classifier's positives without it."""
    spec = _examples(tmp_path, "close-right-drawer")
    update = {"grip_memory": True, "max_trajectories": 1, "min_trajectories": 1, "label_queries": 7}
    cfg = FROZEN.model_copy(update=update)
    trainer = Trainer(cfg, tmp_path / "run", load_domain(DOMAIN), {spec.name: spec})  # type: ignore[attr-defined, dict-item]
    with pytest.MonkeyPatch.context() as mp:  # the person says every stage holds in every frame
        mp.setattr(trainer_module, "person_labels", lambda reached, names, k: np.ones((len(reached), len(names))))
        trainer.train([spec.name])  # type: ignore[attr-defined]
    trainer.close()  # type: ignore[attr-defined]
    assert trainer._labelled[f"{spec.name}/closed"] > 0  # type: ignore[attr-defined]
    entry = trainer.D.entries[-1]
    z, _ = trainer._latent(entry.index)
    record = trainer.D.record(entry.index)["info"]
    commands = [record["grip"], *trainer.D.steps(entry.index)["actions"][:, 4].tolist()]
    assert z.shape[-1] == cfg.z_dim + 1
    assert z[:, -1].tolist() == [2 * c - 1 for c in commands]
    assert trainer.model.f_T.net[0].in_features == cfg.z_dim + 5  # f_T reads z and the action, no memory


def test_the_gripper_latch_lets_go_once_in_exploration_eq5_and_eq4s_maximum(tmp_path: Path) -> None:
    """``mpc.gripper_latch``: once a skill's executed command is open every later one is, in its random
    actions, its MPC's candidates and its collected D; Eq. 4's and the value head's maximum at a latent
    whose memory is open is over open commands only. Off, nothing changes."""
    g = lambda: torch.Generator().manual_seed(7)  # noqa: E731
    seqs = SPACE.sample_sequences(400, 5, 0.0, 1.0, g())
    latched = SPACE.latch(seqs.clone(), 1.0)
    assert torch.equal(latched[..., :4], seqs[..., :4]), "only the gripper changes"
    assert torch.all(latched[:, 1:, 4] <= latched[:, :-1, 4]), "never shut again after an open step"
    assert torch.equal(latched[:, 0, 4], seqs[:, 0, 4]) and bool((latched[..., 4] == 1).all(1).any())
    assert torch.all(SPACE.latch(seqs.clone(), 0.0)[..., 4] == 0.0), "let go before: open throughout"
    assert torch.equal(SPACE.latch(seqs.clone(), None), latched)
    # Eq. 5 with a value that is the memory (+1 shut): shut wins, unless the hand has let go.
    stage = "toy/goal"
    cfg = FROZEN.model_copy(update={"grip_memory": True, "mpc": MPCConfig(m0=16, m1=4, L=1, fast=True)})
    model = EmberModel(cfg)
    model.add_stage(stage)

    class Last(torch.nn.Module):  # the last input: the memory for V, the action's gripper for Q
        def forward(self, x: torch.Tensor) -> torch.Tensor:
            return x[..., -1:]

    model.V(stage).net = Last()  # type: ignore[assignment]
    z = torch.randn(1, cfg.z_dim)
    latch_cfg = cfg.mpc.model_copy(update={"gripper_latch": True})

    def pick(mpc: MPCConfig, grip: float, seed: int) -> float:
        generator = torch.Generator().manual_seed(seed)
        return float(select_action(model, z, stage, mpc, SPACE, generator=generator, previous_grip=grip)[4])

    for i in range(4):
        assert pick(cfg.mpc, 0.0, i) == 1.0 and pick(latch_cfg, 1.0, i) == 1.0
        assert pick(latch_cfg, 0.0, i) == 0.0, "let go once: the shut candidates are gone"
    # Eq. 4's target and the value head's: max over sampled actions of a Q that is the action's command.
    model.Q(stage, target=True).net = Last()  # type: ignore[assignment]
    model.Q(stage).net = Last()  # type: ignore[assignment]
    memory = torch.tensor([-1.0, 1.0, -1.0, 1.0])  # open, shut, open, shut
    z_next = torch.cat([torch.randn(4, cfg.z_dim), memory[:, None]], dim=1)
    r = torch.zeros(4)
    free = losses.q_target(model, stage, z_next, SPACE, 16, 0.5, g(), r)
    held = losses.q_target(model, stage, z_next, SPACE, 16, 0.5, g(), r, latch=True)
    assert free.tolist() == [0.5] * 4, "some sampled action is shut everywhere"
    assert held.tolist() == [-0.5, 0.5, -0.5, 0.5]
    assert losses.value_target(model, stage, z_next, SPACE, 16, g(), latch=True).tolist() == [-1.0, 1.0, -1.0, 1.0]
    # A run: exploration (every action random, fair coins) and D let go once.
    spec = _examples(tmp_path, "place-on-desk")  # it begins with the item held
    spec = spec.model_copy(update={"mpc": {"gripper_latch": True}})  # type: ignore[attr-defined]
    update = {"grip_memory": True, "max_trajectories": 2, "min_trajectories": 2, "epsilon": 1.0}
    trainer = Trainer(FROZEN.model_copy(update=update), tmp_path / "run", load_domain(DOMAIN), {spec.name: spec})
    trainer.train([spec.name])  # type: ignore[attr-defined]
    trainer.close()  # type: ignore[attr-defined]
    assert trainer._latched == {spec.name}  # type: ignore[attr-defined]
    episodes = [e.index for e in trainer.D.entries if e.skill == spec.name]
    opened = 0
    for i in episodes:
        commands = np.array([trainer.D.record(i)["info"]["grip"], *trainer.D.steps(i)["actions"][:, 4]])
        assert np.all(np.diff(commands) <= 0), commands
        opened += int(commands[0] == 1 and (commands == 0).any())
    assert opened > 0, "held as it began, the coins opened the hand"


def test_release_steps_end_a_latched_skill_after_it_let_go_and_eq4_stops_there(tmp_path: Path) -> None:
    """``mpc.release_steps``: a latched skill ends that many steps after the step that let go, in
    training as in evaluation, and Eq. 4 does not bootstrap past such an end (y = r there)."""
    with pytest.raises(ValueError, match="it needs gripper_latch"):
        MPCConfig(release_steps=3)
    # Eq. 4's target with a Q that is 1 everywhere: gamma where the episode runs on, r where it ended.
    stage = "toy/goal"
    model = EmberModel(FROZEN)
    model.add_stage(stage)

    class One(torch.nn.Module):
        def forward(self, x: torch.Tensor) -> torch.Tensor:
            return torch.ones(*x.shape[:-1], 1)

    model.Q(stage, target=True).net = One()  # type: ignore[assignment]
    z_next, r = torch.randn(4, FROZEN.z_dim), torch.tensor([0.0, 0.0, 1.0, 0.0])
    y = losses.q_target(model, stage, z_next, SPACE, 4, 0.5, r=r, done=torch.tensor([0.0, 1.0, 1.0, 0.0]))
    assert y.tolist() == [0.5, 0.0, 1.0, 0.5]
    # A run whose every action is random (fair coins): each episode ends two steps after it let go.
    spec = _examples(tmp_path, "place-on-desk")  # it begins with the item held
    spec = spec.model_copy(update={"mpc": {"gripper_latch": True, "release_steps": 2}})  # type: ignore[attr-defined]
    update = {"grip_memory": True, "max_trajectories": 3, "min_trajectories": 3, "epsilon": 1.0, "H_train": 12}
    trainer = Trainer(FROZEN.model_copy(update=update), tmp_path / "run", load_domain(DOMAIN), {spec.name: spec})
    trainer.train([spec.name])  # type: ignore[attr-defined]
    trainer.close()  # type: ignore[attr-defined]
    ended = 0
    for e in trainer.D.entries:
        commands = trainer.D.steps(e.index)["actions"][:, 4]
        released = bool(trainer.D.steps(e.index).get("terminal", False))
        opened = np.flatnonzero(commands == 0)
        if released:
            ended += 1
            assert len(commands) == opened[0] + 3 < 12, "the step that let go, then two more"
            done = trainer._terminal([(e.index, len(commands) - 2)], 2)  # type: ignore[attr-defined]
            assert done is not None and done.tolist() == [0.0, 1.0], "its last frame is the end"
        else:
            assert len(opened) <= 2 and len(commands) == 12, "never let go for three steps: it ran on"
    assert ended > 0


def test_gripper_split_takes_the_release_the_best_sequences_put_off() -> None:
    """``mpc.gripper: split`` (with the latch): open now when the best candidate that lets go within its horizon
    outscores the best that holds, else keep the command; the winner's own first step may hold either way."""
    with pytest.raises(ValueError, match="it needs gripper_latch"):
        MPCConfig(gripper="split")
    stage = "toy/goal"
    cfg = FROZEN.model_copy(update={"grip_memory": True, "mpc": MPCConfig(m0=32, m1=4, L=4, fast=True)})
    model = EmberModel(cfg)
    model.add_stage(stage)

    class Memory(torch.nn.Module):  # the value: the memory times a sign (+1 shut, -1 open)
        sign = 1.0

        def forward(self, x: torch.Tensor) -> torch.Tensor:
            return self.sign * x[..., -1:]

    value = Memory()
    model.V(stage).net = value  # type: ignore[assignment]
    z = torch.randn(1, cfg.z_dim)
    latch = cfg.mpc.model_copy(update={"gripper_latch": True, "gripper_keep": 0.8})
    split = latch.model_copy(update={"gripper": "split"})

    def pick(mpc: MPCConfig, seed: int) -> float:
        generator = torch.Generator().manual_seed(seed)
        return float(select_action(model, z, stage, mpc, SPACE, generator=generator, previous_grip=1.0)[4])

    value.sign = -1.0  # letting go scores best: the winners end open, most still shut at their first step
    assert {pick(split, i) for i in range(8)} == {0.0}
    assert 1.0 in {pick(latch, i) for i in range(8)}, "the winner's first step put the release off"
    value.sign = 1.0  # holding scores best: the command is kept
    assert {pick(split, i) for i in range(8)} == {1.0}
