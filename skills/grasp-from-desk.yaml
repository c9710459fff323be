# grasp-from-desk: stages and examples (see docs/sim.md). The middle stage and the kept gripper
# command are the twentieth session's (docs/journal.md, "A twentieth session"): the shipped
# networks were trained with them, on the shipped encoder with a colour cue of their own.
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
mpc:
  gripper_keep: 0.97  # the robot's gripper command persists (docs/journal.md, "A sixteenth session" and "A twentieth session")
  stage_rule: recheck  # the stage read afresh every frame (docs/journal.md, "A thirty-eighth session")
