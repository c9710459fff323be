# place-on-desk: stages and examples (see docs/sim.md)
name: place-on-desk
action: place-on-desk
description: Put the object in the gripper down on the desk.
rows:
- place-on-desk
stages:
- name: over-desk
  description: the held object above the desk
  when:
  - over desk
- name: placed
  description: the object resting at the desk, the gripper open
  when:
  - holds (at ? desk)
  - not (grasped robot)
mpc:
  stage_rule: recheck  # the stage read afresh every frame (docs/journal.md, "A thirty-eighth session")
