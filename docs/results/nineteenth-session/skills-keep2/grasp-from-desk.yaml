# grasp-from-desk as shipped (two stages), with the robot's gripper command kept as the place skills keep it
# (mpc.gripper_keep): the nineteenth session's addendum 11 (docs/results/nineteenth-session/protocol.md; not shipped)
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
mpc:
  gripper_keep: 0.97  # the robot's gripper command persists (docs/results.md, "A sixteenth session")
