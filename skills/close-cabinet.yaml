# close-cabinet: stages and examples (see docs/sim.md)
name: close-cabinet
action: close-cabinet
description: Lower the cabinet's open door shut.
rows:
- close-cabinet
stages:
- name: handle-grasped
  description: the handle of the open door held in the gripper
  when:
  - holding-handle cabinet
- name: closed
  description: the cabinet's door shut
  when:
  - shut cabinet
