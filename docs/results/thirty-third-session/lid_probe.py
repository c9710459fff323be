"""Does the cabinet's lid stay out of the cabinet? (docs/results.md, "A thirty-third session", 5).

Run from the repository root::

    python docs/results/thirty-third-session/lid_probe.py

A probe of the scene, no learning. The lid's hinge has the limits (0, max_angle), but the door
is a link of the furniture's one multibody, which does not collide with itself, so nothing but
the joint limit holds the lid up. Printed: (1) the shut lid pressed on its middle by an external
force for one second; (2) the lid put below shut (or past its top limit) and left alone for two
seconds; (3) a drawer put 3 cm inside the chest and left for one second, for comparison.
"""

from __future__ import annotations

import pybullet as p

from sim.scene import DeskScene


def main() -> None:
    with DeskScene() as s:
        c, f, lid = s.client, s.furniture, s.links["cabinet"]
        for force in (40, 1000):
            s.reset_world()
            for _ in range(240):
                middle = p.getLinkState(f, lid, physicsClientId=c)[0]
                p.applyExternalForce(f, lid, (0, 0, -force), middle, p.WORLD_FRAME, physicsClientId=c)
                p.stepSimulation(physicsClientId=c)
            print(f"the shut lid pressed down with {force} N for 1 s: {s.location_q('cabinet'):+.3f} rad")
        for q in (-0.05, -0.3, 1.9):
            s.reset_world()
            p.resetJointState(f, lid, q, physicsClientId=c)
            for _ in range(480):
                p.stepSimulation(physicsClientId=c)
            print(f"the lid set to {q:+.2f} rad and left for 2 s: {s.location_q('cabinet'):+.3f} rad")
        for drawer in ("left-drawer", "right-drawer"):
            s.reset_world()
            p.resetJointState(f, s.links[drawer], -0.03, physicsClientId=c)
            for _ in range(240):
                p.stepSimulation(physicsClientId=c)
            print(f"the {drawer} set 3 cm inside the chest and left for 1 s: {s.location_q(drawer):+.3f} m")


if __name__ == "__main__":
    main()
