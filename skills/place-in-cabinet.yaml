# place-in-cabinet: stages, examples (see docs/sim.md) and its MPC setting
name: place-in-cabinet
action: place-in-cabinet
description: Put the object in the gripper into the open cabinet.
rows:
- place-in-cabinet
stages:
- name: over-cabinet
  description: the held object above the cabinet
  when:
  - over cabinet
- name: placed
  description: the object resting at the cabinet, the gripper open
  when:
  - holds (at ? cabinet)
  - not (grasped robot)
mpc:
  gripper_keep: 0.97  # the robot's gripper command persists (docs/journal.md, "A sixteenth session")
  L: 2  # Eq. 5 scores V two predicted steps ahead, not five (docs/journal.md, "A twenty-seventh session")
  stage_rule: recheck  # the stage read afresh every frame (docs/journal.md, "A thirty-eighth session")
