# place-in-left-drawer: stages, examples (see docs/sim.md) and its MPC setting
name: place-in-left-drawer
action: place-in-left-drawer
description: Put the object in the gripper into the open left drawer.
rows:
- place-in-left-drawer
stages:
- name: over-left-drawer
  description: the held object above the left drawer
  when:
  - over left-drawer
- name: placed
  description: the object resting at the left drawer, the gripper open
  when:
  - holds (at ? left-drawer)
  - not (grasped robot)
mpc:
  gripper_keep: 0.97  # the robot's gripper command persists (docs/journal.md, "A sixteenth session")
  stop_frames: 3  # believed done on three frames running (docs/journal.md, "A thirty-seventh session")
  stage_rule: recheck  # the stage read afresh every frame (docs/journal.md, "A thirty-eighth session")
