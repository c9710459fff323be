# The twenty-third session's arm G-right (protocol.md, addendum 5): grasp-from-desk's shipped three
# stages and kept gripper (skills/grasp-from-desk.yaml), for the right drawer.
name: grasp-from-right-drawer
action: grasp-from-right-drawer
description: Pick up one object from the open right drawer (alone, or in a clutter of three), not from
  its corners.
rows:
- grasp-from-right-drawer/single
- grasp-from-right-drawer/clutter
stages:
- name: around-object
  description: the open gripper around an object at the right drawer
  when:
  - around-item right-drawer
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
