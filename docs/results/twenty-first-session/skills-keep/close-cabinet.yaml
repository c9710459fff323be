# close-cabinet: stages and examples (see docs/sim.md)
name: close-cabinet
action: close-cabinet
description: Lower the cabinet's open door shut.
rows:
- close-cabinet
# One stage (ours): with an "at-handle" (or "handle-grasped") stage first, its classifier never
# fired on the robot's own frames in the fourth training and the skill never left it; the final
# stage's own Q-function closed the drawer from the same data (docs/results.md, "A fourth training").
stages:
- name: closed
  description: the cabinet's door shut
  when:
  - shut cabinet
