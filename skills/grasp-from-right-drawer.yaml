# grasp-from-right-drawer: stages and examples (see docs/sim.md)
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
- name: grasped
  description: an object held in the closed gripper, lifted
  when:
  - holds (in ? robot)
  - lifted
mpc:
  stage_rule: recheck  # the stage read afresh every frame (docs/journal.md, "A thirty-eighth session")
  # done when the planner's grounding (the grounding heads) reads an item held, not when the
  # `grasped` classifier fires: it held its item for a few frames and dropped it before that
  # classifier believed it (docs/journal.md, "A fortieth session")
  stop_by: grounding
