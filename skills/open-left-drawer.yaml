# open-left-drawer: stages and examples (see docs/sim.md)
name: open-left-drawer
action: open-left-drawer
description: Pull the left drawer open by its handle.
rows:
- open-left-drawer
stages:
- name: at-handle
  description: the open gripper at the handle
  when:
  - near-handle left-drawer
- name: handle-grasped
  description: the handle held in the gripper
  when:
  - holding-handle left-drawer
- name: opened
  description: the left drawer open
  when:
  - holds (opened left-drawer)
mpc:
  L: 2  # Eq. 5 scores V two predicted steps ahead, not five (docs/journal.md, "A twenty-seventh session")
  stage_rule: recheck  # the stage read afresh every frame (docs/journal.md, "A thirty-eighth session")
  # done when the planner's grounding (the grounding heads) has read the drawer open on two frames
  # running, not when the `opened` classifier fires: that classifier misses most of the robot's
  # own opened frames, and the skill pushed on past an opening (docs/journal.md, "A fortieth session")
  stop_by: grounding
  stop_frames: 2
