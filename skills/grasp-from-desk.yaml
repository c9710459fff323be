# grasp-from-desk: stages and examples (see docs/sim.md)
name: grasp-from-desk
action: grasp-from-desk
description: Pick up one object, of novel geometry or texture, from the desk (alone, or in a clutter of
  three).
rows:
- grasp-from-desk/single
- grasp-from-desk/clutter
stages:
- name: around-object
  description: the open gripper around an object at the desk
  when:
  - around-item desk
- name: grasped
  description: an object held in the closed gripper, lifted
  when:
  - holds (in ? robot)
  - lifted
