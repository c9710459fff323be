# The twenty-third session's arms O5 and O6 (protocol.md, addendum 9): open-cabinet.yaml with a
# stage half way up the door's arc.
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
- name: lifted
  description: the door lifted past 0.8 rad, half way up its arc
  when:
  - past cabinet 0.8
- name: opened
  description: the cabinet open
  when:
  - holds (opened cabinet)
mpc:
  gripper_keep: 0.97  # the handle held while the door goes up
