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
  stage_rule: recheck  # the stage read afresh every frame (docs/journal.md, "A thirty-eighth session")
