# open-cabinet: stages and examples (see docs/sim.md)
name: open-cabinet
action: open-cabinet
description: Lift the cabinet's door open by its handle.
rows:
- open-cabinet
stages:
- name: at-handle
  description: the open gripper at the handle
  when:
  - near-handle cabinet
- name: handle-grasped
  description: the handle held in the gripper
  when:
  - holding-handle cabinet
- name: opened
  description: the cabinet open
  when:
  - holds (opened cabinet)
mpc:
  gripper_keep: 0.97  # the twenty-third session's arms O1 and O2: the handle held while the door goes up
