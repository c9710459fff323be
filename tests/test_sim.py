"""The desk scene: every skill is doable through the 5-D action, ground truth flips as the domain says."""

from __future__ import annotations

import numpy as np
import pybullet as p
import pytest
from catalog import DOMAIN
from gymnasium.utils.env_checker import check_env

from ember_tamp.evaluation import effects_hold, skill_success
from ember_tamp.planning.domain import load_domain
from sim import oracle, perturb, samplers, truth
from sim.config import load_config
from sim.env import EmberDeskEnv
from sim.scene import DeskScene

SPEC = load_domain(DOMAIN)


@pytest.fixture(scope="module")
def scene() -> DeskScene:
    with DeskScene() as s:
        yield s


def _preconditions_hold(action: str, targets: tuple[str, ...], atoms: frozenset[str]) -> bool:
    schema = SPEC.actions[action]
    item = [v for v, t in schema.params if t != "robot"]
    bindings = [{"?r": "robot", **({item[0]: t} if item else {})} for t in (targets or ("",))]
    for b in bindings:
        ok = True
        for lit in schema.preconditions:
            atom = "(" + " ".join([lit.predicate, *(b.get(a, a) for a in lit.args)]) + ")"
            ok &= (atom in atoms) == lit.positive
        if ok:
            return True
    return False


@pytest.mark.parametrize("row", samplers.SKILL_ROWS)
def test_oracle_skill_flips_ground_truth(scene: DeskScene, row: str) -> None:
    """From seeded test-object starts the preconditions hold; after the oracle the effects do.

    And they still do once the arm is home, as the executive returns it after every skill (an
    oracle run to its end, under the classifiers' grounding, must not undo its own effect).
    """
    for trial in range(3):
        start = samplers.sample_skill(scene, row, np.random.default_rng([7, trial]), "test")
        assert start.action is not None
        before = truth.ground_truth(scene)
        assert _preconditions_hold(start.action, start.targets, before), (row, sorted(before))
        assert not skill_success(SPEC, start.action, start.targets, before)
        steps = oracle.run(scene, oracle.ORACLES[start.action](scene, start.targets), 100)
        after = truth.ground_truth(scene)
        assert skill_success(SPEC, start.action, start.targets, after), (row, trial, steps, sorted(after))
        oracle.run(scene, oracle.arm_reset(scene), 100)
        home = truth.ground_truth(scene)
        assert skill_success(SPEC, start.action, start.targets, home), (row, trial, "at home", sorted(home))


def test_a_drawer_the_oracle_opens_carries_what_lies_in_it(scene: DeskScene) -> None:
    """The arm's joint targets ramp over a step (``physics.ramp``), so a drawer pulled by its knob
    moves smoothly and an item in it stays where it lay, within reach of the oracle's grasp.

    With the targets set at once (``ramp: 1``) this draw's item slid 9 cm to the back of the
    drawer, under the chest, and the grasp missed it (docs/results/thirty-first-session/slide.py).
    """
    from ember_tamp.planning.lint import load_problem

    problem = load_problem(DOMAIN.parent.parent / "goals" / "rearrange.pddl", SPEC)
    scene.reset_world()
    samplers.sample_init(
        scene,
        problem.init,
        {"object1": "item", "object2": "item", "object3": "item"},
        np.random.default_rng([4, 77]),
        "val",
    )

    def depth() -> float:
        return float(scene.pose(scene.items["object2"].body)[0][0] - scene.drawer_point("left-drawer", (0, 0, 0))[0])

    before = depth()
    oracle.run(scene, oracle.open_drawer(scene, "left-drawer"), 100)
    oracle.run(scene, oracle.arm_reset(scene), 100)
    assert abs(depth() - before) < 0.03, (before, depth())
    oracle.run(scene, oracle.grasp(scene, "left-drawer", ("object2",)), 100)
    assert scene.grasp is not None and scene.grasp.item == "object2"


def test_the_arm_reset_leaves_a_door_just_past_vertical_open(scene: DeskScene) -> None:
    """The executive stops a skill the moment its effect holds; the reset after it must not undo it.

    Stopped at 1.62 rad and let go of, the door was dragged shut by the fingers of an arm
    heading home at once; the reset now rises off the handle first.
    """
    scene.reset_world()
    oracle.run(scene, oracle.open_cabinet(scene), 100, until=lambda: "(opened cabinet)" in truth.ground_truth(scene))
    assert scene.location_q("cabinet") < 1.7  # stopped just past the threshold, not at the script's end
    oracle.run(scene, oracle.arm_reset(scene), 100)
    assert "(opened cabinet)" in truth.ground_truth(scene)


def test_the_arm_reset_lets_the_fingers_open_before_it_draws_the_hand_away(scene: DeskScene) -> None:
    """A skill stopped the frame after its release leaves the fingers opening around the item.

    Drawn away at once, they carried a just-placed item home with the hand, where it fell on the
    chest's top, out of every skill's reach (Table 2's organize-desk under the truth; docs/journal.md,
    "A fiftieth session"). The reset now waits, the hand open and still, as ``place`` itself does;
    once the fingers are open it is the return home at once, as before.
    """
    start = samplers.sample_skill(scene, "place-in-cabinet", np.random.default_rng([7, 0]), "val")
    placed = lambda: skill_success(SPEC, "place-in-cabinet", start.targets, truth.ground_truth(scene))  # noqa: E731
    oracle.run(scene, oracle.place(scene, "cabinet", start.targets), 100, until=placed)  # as the executive stops it
    assert scene.grasp is None and not oracle.fingers_open(scene), scene.finger_gap()
    at = scene.target_pos.copy()
    reset = oracle.arm_reset(scene)
    for _ in range(oracle.RELEASE_WAIT):
        a = next(reset)
        assert a[4] == oracle.OPEN and not np.any(a[:4]), a
        scene.step(a)
    assert np.allclose(scene.target_pos, at) and oracle.fingers_open(scene)
    assert np.array_equal(next(reset), next(oracle.go_home(scene)))  # then home, as before
    oracle.run(scene, oracle.arm_reset(scene), 100)
    assert placed(), sorted(truth.ground_truth(scene))


def test_a_hand_pressing_on_the_shut_lid_does_not_push_it_into_the_cabinet(scene: DeskScene) -> None:
    """Only the hinge's limit holds the lid (the furniture does not collide with itself), and
    PyBullet's limit does not undo a violation: pressed at its bar the lid went below shut, and
    one put there stayed (a learned open-cabinet trial pressed it to -0.50 rad and left it there;
    docs/journal.md, "A thirty-third session")."""
    give = scene.cfg.cabinet.door.give
    scene.reset_world()
    bar = oracle.handle_point(scene, "cabinet")
    oracle.run(scene, oracle.go(scene, bar + np.array([0, 0, 0.10]), 0.0, 0.0, max_steps=60), 60)
    oracle.run(scene, oracle.go(scene, bar, 0.0, 0.0, max_steps=30), 30)
    lowest: list[float] = []
    oracle.run(scene, oracle.go(scene, bar - np.array([0, 0, 0.10]), 0.0, 0.0, max_steps=20), 20,
               on_step=lambda _: lowest.append(scene.location_q("cabinet")))  # fmt: skip
    assert min(lowest) >= -give - 1e-6, min(lowest)  # without the hold: -0.022
    lid = scene.links["cabinet"]
    for q, back in ((-0.3, -give), (1.95, scene.cfg.cabinet.door.max_angle + give)):
        p.resetJointState(scene.furniture, lid, q, physicsClientId=scene.client)
        scene.step(np.zeros(5))
        assert scene.location_q("cabinet") == pytest.approx(back, abs=0.02)  # without the hold: stays at q


@pytest.mark.parametrize("task", samplers.TASKS)
def test_task_starts_match_the_goal_files(scene: DeskScene, task: str) -> None:
    from ember_tamp.planning.lint import load_problem

    problem = load_problem(DOMAIN.parent.parent / "goals" / f"{task}.pddl", SPEC)
    samplers.sample_task(scene, task, np.random.default_rng(0), "test")
    assert truth.ground_truth(scene) == problem.init


def test_scripted_reorientation_then_insertion(scene: DeskScene) -> None:
    samplers.sample_task(scene, "organize-markers", np.random.default_rng(2), "test")
    for action in ("open-left-drawer", "grasp-from-desk"):
        oracle.run(scene, oracle.ORACLES[action](scene, ("marker1",)), 100)
    assert "(in marker1 robot)" in truth.ground_truth(scene)
    oracle.run(scene, oracle.reorient_marker(scene), 100)
    oracle.run(scene, oracle.ORACLES["insert-marker"](scene, ()), 100)
    assert "(inserted marker1)" in truth.ground_truth(scene)


def test_same_seed_same_images_and_states() -> None:
    actions = np.random.default_rng(0).uniform([-4, -4, -4, -0.3, 0], [4, 4, 4, 0.3, 1], size=(25, 5))

    def rollout() -> tuple[np.ndarray, frozenset[str], np.ndarray]:
        with DeskScene() as s:
            samplers.sample_skill(s, "grasp-from-desk/clutter", np.random.default_rng(5), "train")
            for a in actions:
                s.step(a)
            return s.render(), truth.ground_truth(s), s.pose(s.items["object1"].body)[0]

    a, b = rollout(), rollout()
    assert np.array_equal(a[0], b[0]) and a[1] == b[1] and np.array_equal(a[2], b[2])


def test_gymnasium_env_checker() -> None:
    env = EmberDeskEnv(skill="open-cabinet")
    try:
        check_env(env, skip_render_check=True)
        obs, _ = env.reset(seed=1, options={"task": "rearrange", "objects": "test"})
        assert obs.shape == (4, 64, 64, 3) and obs.dtype == np.uint8
        assert env.ground_truth() == frozenset(
            {"(at object1 desk)", "(at object2 left-drawer)", "(at object3 right-drawer)"}
        )
    finally:
        env.close()


@pytest.mark.parametrize("bad", [[0, 0, 0, 0], [np.nan, 0, 0, 0, 0], [0, 0, np.inf, 0, 1], [[0] * 5]])
def test_bad_actions_rejected(scene: DeskScene, bad: list[float]) -> None:
    with pytest.raises(ValueError):
        scene.step(bad)


def test_actions_are_clipped_to_bounds_and_workspace(scene: DeskScene) -> None:
    samplers.sample_skill(scene, "open-cabinet", np.random.default_rng(0))
    start = scene.target_pos.copy()
    scene.step([100, 0, 0, 5, 0])
    assert scene.target_pos[0] - start[0] == pytest.approx(scene.cfg.robot.max_translation_cm / 100)
    assert scene.target_yaw == pytest.approx(scene.cfg.robot.max_rotation)
    for _ in range(40):
        scene.step([0, 0, -4, 0, 0])
    assert scene.target_pos[2] == pytest.approx(scene.cfg.robot.workspace.low[2])


def test_pixels_only_observation(scene: DeskScene) -> None:
    obs = scene.render()
    assert obs.shape == (len(scene.cameras), 64, 64, 3) and obs.dtype == np.uint8
    assert scene.cameras == ("wrist", "left-shoulder", "right-shoulder", "left-waist")


def test_the_segmentation_names_what_each_camera_shows(scene: DeskScene) -> None:
    """Privileged, for measuring the scene: body and link per pixel, in the observation's very views."""
    scene.reset_world()
    scene.set_location("cabinet", scene.cfg.cabinet.door.max_angle)
    bodies, links = scene.segmentation()
    assert bodies.shape == links.shape == (len(scene.cameras), 64, 64)
    assert np.all(links[bodies < 0] == -1)  # nothing shown, no link
    door = (bodies == scene.furniture) & (links == scene.links["cabinet"])
    shoulder = scene.cameras.index("left-shoulder")
    assert door[shoulder].sum() > 100  # the open lid, seen from the left shoulder
    assert np.any(bodies == scene.robot)  # the arm, in some view
    only, _ = scene.segmentation(("left-shoulder",))
    assert np.array_equal(only[0], bodies[shoulder])


def test_splits_are_disjoint() -> None:
    splits = {s: set(samplers.object_models(s)) for s in samplers.SPLITS}
    assert (
        not (splits["train"] & splits["test"])
        and not (splits["train"] & splits["val"])
        and not (splits["val"] & splits["test"])
    )
    looks = {s: {tuple(sorted(m.items())) for m in samplers.marker_looks(s)} for s in samplers.SPLITS}
    assert not (looks["train"] & looks["test"])


def test_perturbations(scene: DeskScene) -> None:
    rng = np.random.default_rng(0)
    samplers.sample_skill(scene, "place-in-left-drawer", rng)
    assert perturb.perturb(scene, "drop", rng) == "knocked object1 out of the gripper"
    for _ in range(10):
        scene.step([0, 0, 0, 0, 0])
    atoms = truth.ground_truth(scene)
    assert "(in object1 robot)" not in atoms and "(grasped robot)" not in atoms
    assert perturb.perturb(scene, "close", rng) == "closed left-drawer"
    assert "(opened left-drawer)" not in truth.ground_truth(scene)
    assert perturb.perturb(scene, "drop", rng) is None
    samplers.sample_skill(scene, "grasp-from-right-drawer/single", rng)
    assert perturb.perturb(scene, "move", rng) == "moved object1 to the desk"
    for _ in range(10):
        scene.step([0, 0, 0, 0, 0])
    assert "(at object1 desk)" in truth.ground_truth(scene)


def test_drawer_carries_its_contents(scene: DeskScene) -> None:
    samplers.sample_task(scene, "rearrange", np.random.default_rng(3), "test")
    scene.set_location("left-drawer", scene.cfg.chest.drawer.travel)
    scene.step([0, 0, 0, 0, 0])
    atoms = truth.ground_truth(scene)
    assert {"(opened left-drawer)", "(at object2 left-drawer)"} <= atoms


def test_effects_hold_is_closed_world() -> None:
    schema = SPEC.actions["close-cabinet"]
    assert effects_hold(schema, {"?r": "robot"}, frozenset())
    assert not effects_hold(schema, {"?r": "robot"}, frozenset({"(opened cabinet)"}))


@pytest.mark.parametrize(
    "row,undone",
    [
        ("open-left-drawer", "(opened left-drawer)"),
        ("close-cabinet", None),
        ("grasp-from-desk/single", "(in object1 robot)"),
    ],
)
def test_reset_strategies_undo_the_skill(scene: DeskScene, row: str, undone: str | None) -> None:
    """The paper's resets: after the skill succeeded, its reset restores the skill's start."""
    from sim import resets

    start = samplers.sample_skill(scene, row, np.random.default_rng(4), "train")
    assert start.action is not None
    before = truth.ground_truth(scene)
    oracle.run(scene, oracle.ORACLES[start.action](scene, start.targets), 100)
    assert skill_success(SPEC, start.action, start.targets, truth.ground_truth(scene))
    resets.reset_after(scene, start.action, start.targets)
    after = truth.ground_truth(scene)
    if undone is not None:
        assert undone not in after
    assert after == before  # the skill can be tried again from the same symbolic state
    home = np.array(scene.cfg.robot.home_ee)
    assert np.linalg.norm(scene.ee_pose()[0] - home) < 0.03


def test_user_example_folder_is_read_like_generated_ones(tmp_path) -> None:
    from ember_tamp.observation import tile, write_image
    from sim.examples import load_examples

    rng = np.random.default_rng(0)
    frames = rng.integers(0, 255, size=(3, 4, 64, 64, 3), dtype=np.uint8)
    for i, f in enumerate(frames):
        write_image(tmp_path / f"photo{i}.png", tile(f))
    loaded = load_examples(tmp_path, 4)
    assert loaded.shape == (3, 4, 64, 64, 3) and np.array_equal(loaded, frames)


@pytest.mark.parametrize(
    "row", ["open-left-drawer", "close-cabinet", "grasp-from-desk/clutter", "place-in-right-drawer", "insert-marker"]
)
def test_reset_approach_brings_the_arm_to_the_site_and_changes_nothing(scene: DeskScene, row: str) -> None:
    """The training start after the paper's reset motion: the arm near the site, the atoms as they were."""
    from sim import resets

    rng = np.random.default_rng(3)
    start = samplers.sample_skill(scene, row, rng)
    assert start.action is not None
    home, _ = scene.ee_pose()
    before = truth.ground_truth(scene)
    steps = oracle.run(scene, resets.approach(scene, start.action, start.targets, rng), 80)
    after, _ = scene.ee_pose()
    assert 0 < steps < 80
    assert np.linalg.norm(after - home) > 0.05
    assert truth.ground_truth(scene) == before


@pytest.mark.parametrize(("jitter_cm", "height_cm"), [(0.0, 8.0), (1.0, 8.0), (1.0, 1.0)])
def test_a_grasps_reset_start_lies_within_its_jitter_of_an_item(
    scene: DeskScene, jitter_cm: float, height_cm: float
) -> None:
    """``reset_jitter_cm`` and ``reset_height_cm`` bound where a grasp's reset start leaves the hand.

    Unless the furniture stops the hand on its way down: the shut cabinet's bar stands over the
    desk region's far edge, and the hand may come to rest on it there (seed 1's item).
    """
    import pybullet as p

    from sim import resets

    free = 0
    for seed in range(4):
        rng = np.random.default_rng(seed)
        start = samplers.sample_skill(scene, "grasp-from-desk/single", rng)
        assert start.action is not None
        oracle.run(scene, resets.approach(scene, start.action, start.targets, rng, jitter_cm, height_cm), 80)
        if p.getContactPoints(scene.robot, scene.furniture, physicsClientId=scene.client):
            continue
        free += 1
        ee, _ = scene.ee_pose()
        offsets = [ee - scene.pose(scene.items[t].body)[0] for t in start.targets]
        nearest = min(offsets, key=lambda d: float(np.linalg.norm(d[:2])))
        assert np.linalg.norm(nearest[:2]) < (jitter_cm * np.sqrt(2) + 1.5) / 100
        assert abs(nearest[2] - height_cm / 100) < 0.04  # the vertical jitter, ±3 cm, and the controller's tolerance
    assert free >= 3


def test_a_layout_without_room_is_drawn_again(scene: DeskScene, monkeypatch: pytest.MonkeyPatch) -> None:
    real = samplers._sample_skill
    calls = {"n": 0}

    def crowded(*args: object) -> samplers.Start:
        calls["n"] += 1
        if calls["n"] < 3:
            raise samplers.NoRoom("no free spot left in right-drawer")
        return real(*args)  # type: ignore[arg-type]

    monkeypatch.setattr(samplers, "_sample_skill", crowded)
    start = samplers.sample_skill(scene, "grasp-from-right-drawer/clutter", np.random.default_rng(0))
    assert calls["n"] == 3 and start.action == "grasp-from-right-drawer"


def test_staged_examples_set_only_a_drawer_or_the_door() -> None:
    from sim.examples import _settable

    assert _settable(("shut right-drawer",)) == [("right-drawer", "shut")]
    assert _settable(("holds (opened cabinet)",)) == [("cabinet", "opened")]
    assert _settable(("not (opened left-drawer)",)) == [("left-drawer", "shut")]
    assert _settable(("holds (at ? cabinet)", "not (grasped robot)")) == []
    assert _settable(("near-handle left-drawer", "holds (opened left-drawer)")) == []


def test_a_forgotten_snapshot_is_freed() -> None:
    with DeskScene() as scene:
        snap = scene.snapshot()
        scene.restore(snap)
        scene.forget(snap)
        with pytest.raises(Exception, match="restore state"):
            scene.restore(snap)


def test_a_stage_part_way_open_reads_the_joint(scene: DeskScene) -> None:
    from sim import stages

    scene.reset_world()
    assert stages.check_when("past left-drawer 0.06") is None
    assert "LOCATION one of" in (stages.check_when("past desk 0.06") or "")
    assert "Q a number" in (stages.check_when("past cabinet far") or "")
    scene.set_location("left-drawer", 0.05)
    assert not stages.holds(scene, "past left-drawer 0.06")
    scene.set_location("left-drawer", 0.08)
    assert stages.holds(scene, "past left-drawer 0.06") and not truth.opened(scene, "left-drawer")
    assert not stages.holds(scene, "past right-drawer 0.06")


def test_a_stage_on_the_way_to_shut_reads_the_joint_below_its_value(scene: DeskScene) -> None:
    from sim import stages

    scene.reset_world()
    assert stages.check_when("below cabinet 1.35") is None
    assert "'below LOCATION Q'" in (stages.check_when("below desk 1.35") or "")
    scene.set_location("cabinet", scene.cfg.cabinet.door.max_angle)  # open, leaning on its stop
    assert not stages.holds(scene, "below cabinet 1.35") and stages.holds(scene, "past cabinet 1.35")
    scene.set_location("cabinet", 1.2)  # tipped forward: not open, not yet shut
    assert stages.holds(scene, "below cabinet 1.35") and not truth.shut(scene, "cabinet")
    assert not truth.opened(scene, "cabinet")


def test_a_reaching_stage_is_the_hand_within_its_radius_of_the_handle(scene: DeskScene) -> None:
    from sim import oracle, stages

    scene.reset_world()
    assert stages.check_when("near-handle cabinet 10") is None and stages.check_when("near-handle cabinet") is None
    assert "LOCATION one of" in (stages.check_when("near-handle desk 10") or "")
    assert "CM a number" in (stages.check_when("near-handle cabinet far") or "")
    gap = float(np.linalg.norm(scene.ee_pose()[0] - oracle.handle_point(scene, "left-drawer")))
    assert gap > 0.03, "home is not at the handle"
    assert stages.holds(scene, f"near-handle left-drawer {100 * gap + 1:.1f}")
    assert not stages.holds(scene, f"near-handle left-drawer {100 * gap - 1:.1f}")
    assert not stages.holds(scene, "near-handle left-drawer")


def test_a_stage_low_over_the_cup_holds_on_the_way_down_not_high_above_it(scene: DeskScene) -> None:
    from sim import stages

    assert stages.check_when("over holder 7") is None and stages.check_when("over holder") is None
    assert "'over holder CM'" in (stages.check_when("over holder low") or "")
    assert "'over holder CM'" in (stages.check_when("over cabinet 7") or "")
    start = samplers.sample_skill(scene, "insert-marker", np.random.default_rng(0))
    for _ in oracle.reorient_marker(scene):
        pass
    over, low = [], []

    def record(_: np.ndarray) -> None:
        over.append(stages.holds(scene, "over holder"))
        low.append(stages.holds(scene, "over holder 7"))

    oracle.run(scene, oracle.insert_marker(scene, start.targets), on_step=record)
    assert truth.ground_truth(scene) >= {f"(inserted {start.targets[0]})"}
    first_over = over.index(True)
    assert not low[first_over], "the hand first comes over the cup high above it"
    assert any(low) and all(o for o, w in zip(over, low, strict=True) if w), "low over the cup is over it"


@pytest.mark.parametrize(
    "row, where", [("grasp-from-desk/single", "desk"), ("grasp-from-right-drawer/clutter", "right-drawer")]
)
def test_a_training_crowd_puts_many_objects_at_the_grasp_site(scene: DeskScene, row: str, where: str) -> None:
    start = samplers.sample_skill(scene, row, np.random.default_rng(3), "train", items=6)
    atoms = truth.ground_truth(scene)
    assert len(start.targets) > 3, "more than the row's own one or three"
    assert all(f"(at {t} {where})" in atoms for t in start.targets)
    assert not skill_success(SPEC, start.action, start.targets, atoms)  # nothing held yet
    # Rows other than the grasps ignore it, and the row's own count is unchanged without it.
    assert samplers.sample_skill(scene, "place-on-desk", np.random.default_rng(3), "train", items=6).targets == (
        "object1",
    )
    assert len(samplers.sample_skill(scene, row, np.random.default_rng(3), "train").targets) in (1, 3)


def test_a_grasps_success_is_staged_by_handing_an_item_over(scene: DeskScene) -> None:
    """The person puts one of the start's items into the fingers where the arm is: held, and held fast."""
    from sim.examples import HANDABLE

    start = samplers.sample_skill(scene, "grasp-from-desk/clutter", np.random.default_rng(4))
    oracle.run(scene, oracle.go(scene, np.array([0.45, 0.1, 0.3]), 0.0, oracle.CLOSE, tol=0.01, max_steps=40), 40)
    assert scene.hand_over(start.targets[1])
    atoms = truth.ground_truth(scene)
    assert f"(in {start.targets[1]} robot)" in atoms and f"(at {start.targets[0]} desk)" in atoms
    for _ in range(5):
        scene.step(np.array([0.0, 0.0, 2.0, 0.0, 1.0]))
    assert f"(in {start.targets[1]} robot)" in truth.ground_truth(scene)
    assert {"holds (in ? robot)", "lifted"} <= HANDABLE and "around-item desk" not in HANDABLE


def test_staged_examples_hand_an_item_over_for_every_held_stage(tmp_path) -> None:  # type: ignore[no-untyped-def]
    """A middle stage that is an item held is staged by a hand-over too, not only the final one."""
    import json

    from ember_tamp.skillspec import SkillSpec, StageSpec, find_skill
    from sim.examples import generate

    base = find_skill("grasp-from-desk")
    held = StageSpec(name="closed-on-object", description="an item held", when=("holds (in ? robot)",))
    spec = SkillSpec.model_validate(
        {**base.model_dump(), "stages": [base.stages[0], held, base.stages[-1]], "examples": str(tmp_path)}
    )
    with DeskScene() as scene:
        counts = generate(spec, 3, scene, staged=3)
    assert counts == {"around-object": 3, "closed-on-object": 3, "grasped": 3}
    sources = json.loads((tmp_path / "closed-on-object" / "cameras.json").read_text())["sources"]
    assert sources["staged"] >= 1, sources


def test_a_start_part_way_through_the_solution_lies_that_far_along_it(scene: DeskScene) -> None:
    """``reset_solve``: the scripted solution, run for a share of its steps to the skill's goal."""
    from sim import resets

    goal = ("holds (opened cabinet)",)
    angles, steps = [], []
    for share in (0.0, 0.5, 0.9):
        start = samplers.sample_skill(scene, "open-cabinet", np.random.default_rng(0))
        oracle.run(scene, resets.approach(scene, "open-cabinet", start.targets, np.random.default_rng(1), 0.0), 80)
        steps.append(resets.solve_part(scene, "open-cabinet", start.targets, share, goal))
        angles.append(scene.location_q("cabinet"))
        assert not truth.opened(scene, "cabinet"), "short of the goal"
    assert steps[0] == 0 and 0 < steps[1] < steps[2]
    assert angles[0] < 0.05 and angles[2] > 0.8, angles  # at 90 % of the way the door is well up
    assert scene.grasp is not None and scene.grasp.handle == "cabinet", "the hand holds the handle there"


def test_a_reset_start_part_of_the_way_lies_on_the_approachs_path(scene: DeskScene) -> None:
    """``reset_path``: a start stopped at a share of the approach lies between home and the site."""
    from sim import resets

    rng = np.random.default_rng(0)
    start = samplers.sample_skill(scene, "close-cabinet", rng)
    assert start.action is not None
    home, _ = scene.ee_pose()
    site = oracle.handle_point(scene, "cabinet") + np.array([0.0, 0.0, 0.05])
    gaps = []
    for share in (0.0, 0.5, 1.0):
        samplers.sample_skill(scene, "close-cabinet", np.random.default_rng(0))
        oracle.run(scene, resets.approach(scene, start.action, (), np.random.default_rng(1), 0.0, 8.0, share), 80)
        ee, _ = scene.ee_pose()
        gaps.append((float(np.linalg.norm(ee - home)), float(np.linalg.norm(ee - site))))
    assert gaps[0][0] < 0.08  # share 0: the hand stays at home
    assert gaps[1][0] > 0.15 and gaps[1][1] > 0.15  # half way: away from both ends
    assert gaps[2][1] < 0.06


def test_a_config_replaced_for_a_probe_is_validated_and_leaves_the_cached_one() -> None:
    """Probes of another world copy the scene's configuration (``SceneConfig.replace``)."""
    cfg = load_config()
    old = cfg.replace("physics", ramp=1)
    assert old.physics.ramp == 1 and old.physics.substeps == cfg.physics.substeps
    assert load_config().physics.ramp == cfg.physics.ramp != 1  # the cached one as the file says
    with pytest.raises(ValueError, match="at most substeps"):
        cfg.replace("physics", ramp=cfg.physics.substeps + 1)
