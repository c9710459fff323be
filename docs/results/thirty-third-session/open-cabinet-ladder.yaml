# The thirty-third session's arms LD0 and LD1 (protocol.md, addendum 5): open-cabinet.yaml with a
# ladder of three stages up the door's arc (the twenty-third session's O5 and O6 had one, at 0.8).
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
- name: lifted-quarter
  description: the door lifted past 0.4 rad, a quarter of its arc
  when:
  - past cabinet 0.4
- name: lifted-half
  description: the door lifted past 0.8 rad, half way up its arc
  when:
  - past cabinet 0.8
- name: lifted-most
  description: the door lifted past 1.2 rad, three quarters of its arc
  when:
  - past cabinet 1.2
- name: opened
  description: the cabinet open
  when:
  - holds (opened cabinet)
mpc:
  gripper_keep: 0.97  # the handle held while the door goes up
