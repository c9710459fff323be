# open-right-drawer: stages and examples (see docs/sim.md)
name: open-right-drawer
action: open-right-drawer
description: Pull the right drawer open by its handle.
rows:
- open-right-drawer
stages:
- name: at-handle
  description: the open gripper at the handle
  when:
  - near-handle right-drawer
- name: handle-grasped
  description: the handle held in the gripper
  when:
  - holding-handle right-drawer
- name: opened
  description: the right drawer open
  when:
  - holds (opened right-drawer)
mpc:
  stage_rule: advance  # training only (this session, measure 1): every shipped skill was trained under the old rule
