"""Where the cabinet's lid tips, set at an angle and left alone (the hand at home, still).

Run from the repository root: ``python docs/results/forty-second-session/door_tip.py``. Per start
angle: the angle after 10 control steps and the step the door is first shut (below
``cabinet.door.shut_below``), within 60 steps. The simulator's truth, for the protocol only.
"""

from __future__ import annotations

from sim.scene import DeskScene

with DeskScene(low_poly=True) as scene:
    for start in (1.80, 1.60, 1.55, 1.50, 1.48, 1.45, 1.42, 1.40, 1.35, 1.20):
        scene.set_location("cabinet", start)
        angles = []
        for _ in range(60):
            scene.step([0, 0, 0, 0, 0])
            angles.append(scene.location_q("cabinet"))
        shut = next((i + 1 for i, q in enumerate(angles) if q < scene.cfg.cabinet.door.shut_below), None)
        after = f"{angles[9]:.3f} after 10 steps, {angles[-1]:.3f} after 60"
        print(f"start {start:.2f} rad: {after}; shut at step {shut or '-'}")
