# grasp-from-desk with a middle stage, the item held before it is lifted: the nineteenth session's
# addendum 9 (docs/results/nineteenth-session/protocol.md; a diagnosis, not shipped), with the robot's
# gripper command kept as the place skills keep it (mpc.gripper_keep)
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
- name: held
  description: an object held in the closed gripper (lifted or not)
  when:
  - holds (in ? robot)
- name: grasped
  description: an object held in the closed gripper, lifted
  when:
  - holds (in ? robot)
  - lifted
examples: ../../../../runs/s20/held-examples   # ember-tamp examples --skill grasp-from-desk --skills ../skills --count 100 --out runs/s20/held-examples
mpc:
  gripper_keep: 0.97  # the robot's gripper command persists (docs/results.md, "A sixteenth session")
