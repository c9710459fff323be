# close-left-drawer: stages and examples (see docs/sim.md)
name: close-left-drawer
action: close-left-drawer
description: Push the open left drawer shut.
rows:
- close-left-drawer
stages:
- name: at-handle
  description: the closed gripper against the handle of the open drawer
  when:
  - near-handle left-drawer
  - holds (opened left-drawer)
- name: closed
  description: the left drawer shut
  when:
  - shut left-drawer
