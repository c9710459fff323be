# close-left-drawer: stages and examples (see docs/sim.md)
name: close-left-drawer
action: close-left-drawer
description: Push the open left drawer shut.
rows:
- close-left-drawer
# One stage (ours): with an "at-handle" (or "handle-grasped") stage first, its classifier never
# fired on the robot's own frames in the fourth training and the skill never left it; the final
# stage's own Q-function closed the drawer from the same data (docs/journal.md, "A fourth training").
stages:
- name: closed
  description: the left drawer shut
  when:
  - shut left-drawer
# Done when the last stage's classifier fires on 5 frames running, not on one (ours; the paper
# stops at the first): it fired a few frames before the door or drawer was shut and fell back.
# Suggested by the test trials, then checked on validation trials nothing had seen (docs/journal.md,
# "A twenty-fifth session"); in training it also decides the trajectory's believed success, and so
# the target success rate.
mpc:
  stop_frames: 5
  L: 2  # Eq. 5 scores V two predicted steps ahead, not five (docs/journal.md, "A forty-third session")
