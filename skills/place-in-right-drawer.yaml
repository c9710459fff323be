# place-in-right-drawer: stages, examples (see docs/sim.md) and its MPC setting
name: place-in-right-drawer
action: place-in-right-drawer
description: Put the object in the gripper into the open right drawer.
rows:
- place-in-right-drawer
stages:
- name: over-right-drawer
  description: the held object above the right drawer
  when:
  - over right-drawer
- name: placed
  description: the object resting at the right drawer, the gripper open
  when:
  - holds (at ? right-drawer)
  - not (grasped robot)
mpc:
  gripper_keep: 0.9  # the robot's gripper command persists (docs/journal.md, "A sixteenth session")
  # stage_rule stays advance here: recheck was 5 behind over 80 validation trials (docs/journal.md, "A thirty-eighth session")
