# The twenty-third session's arm G-left (protocol.md, addendum 5): grasp-from-desk's shipped three
# stages and kept gripper (skills/grasp-from-desk.yaml), for the left drawer.
name: grasp-from-left-drawer
action: grasp-from-left-drawer
description: Pick up one object from the open left drawer (alone, or in a clutter of three), not from
  its corners.
rows:
- grasp-from-left-drawer/single
- grasp-from-left-drawer/clutter
stages:
- name: around-object
  description: the open gripper around an object at the left drawer
  when:
  - around-item left-drawer
- name: held
  description: an object held in the closed gripper (lifted or not)
  when:
  - holds (in ? robot)
- name: grasped
  description: an object held in the closed gripper, lifted
  when:
  - holds (in ? robot)
  - lifted
mpc:
  gripper_keep: 0.97
