import numpy as np
from sim.scene import DeskScene
from sim import samplers, oracle, stages
with DeskScene() as scene:
    for seed in range(3):
        start = samplers.sample_skill(scene, "insert-marker", np.random.default_rng(seed))
        for _ in oracle.reorient_marker(scene): pass
        rec = []
        def on_step(a):
            h = scene.grasp is not None and scene.grasp.item is not None
            lo = scene.aabb(scene.items[scene.grasp.item].body)[0][2] - scene.pose(scene.holder)[0][2] if h else None
            rec.append((stages.holds(scene, "over holder"), stages.holds(scene, "over holder 7"), None if lo is None else round(float(lo),3)))
        n = oracle.run(scene, oracle.insert_marker(scene, start.targets), on_step=on_step)
        from sim import truth
        print(seed, n, [r for r in rec if r[0]], truth.ground_truth(scene))
