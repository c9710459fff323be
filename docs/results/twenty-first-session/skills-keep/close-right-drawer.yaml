# close-right-drawer: stages and examples (see docs/sim.md)
name: close-right-drawer
action: close-right-drawer
description: Push the open right drawer shut.
rows:
- close-right-drawer
# One stage (ours): with an "at-handle" (or "handle-grasped") stage first, its classifier never
# fired on the robot's own frames in the fourth training and the skill never left it; the final
# stage's own Q-function closed the drawer from the same data (docs/results.md, "A fourth training").
stages:
- name: closed
  description: the right drawer shut
  when:
  - shut right-drawer
