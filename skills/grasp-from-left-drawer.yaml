# grasp-from-left-drawer: stages and examples (see docs/sim.md)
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
- name: grasped
  description: an object held in the closed gripper, lifted
  when:
  - holds (in ? robot)
  - lifted
mpc:
  stage_rule: recheck  # the stage read afresh every frame (docs/journal.md, "A thirty-eighth session")
  # done when the planner's grounding (the grounding heads) reads an item held, not when the
  # `grasped` classifier fires: on validation it held its item for a few frames and dropped it
  # before that classifier believed it (docs/journal.md, "A fortieth session")
  stop_by: grounding
  L: 3  # Eq. 5 scores V three predicted steps ahead, not five (docs/journal.md, "A forty-fourth session")
