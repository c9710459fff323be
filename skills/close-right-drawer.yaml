# close-right-drawer: stages and examples (see docs/sim.md)
name: close-right-drawer
action: close-right-drawer
description: Push the open right drawer shut.
rows:
- close-right-drawer
stages:
- name: at-handle
  description: the closed gripper against the handle of the open drawer
  when:
  - near-handle right-drawer
  - holds (opened right-drawer)
- name: closed
  description: the right drawer shut
  when:
  - shut right-drawer
