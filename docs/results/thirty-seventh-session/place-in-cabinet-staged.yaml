# place-in-cabinet as skills/place-in-cabinet.yaml, its examples staged where its trajectories go
# (the thirty-seventh session, measure 3):
#   ember-tamp examples --skill place-in-cabinet --skills THIS_FILE --count 100 --staged 70 --wander 30
name: place-in-cabinet
action: place-in-cabinet
description: Put the object in the gripper into the open cabinet.
rows:
- place-in-cabinet
stages:
- name: over-cabinet
  description: the held object above the cabinet
  when:
  - over cabinet
- name: placed
  description: the object resting at the cabinet, the gripper open
  when:
  - holds (at ? cabinet)
  - not (grasped robot)
mpc:
  gripper_keep: 0.97  # the robot's gripper command persists (docs/results.md, "A sixteenth session")
  L: 2  # Eq. 5 scores V two predicted steps ahead, not five (docs/results.md, "A twenty-seventh session")
examples: ../../../runs/s39/staged-examples/place-in-cabinet
