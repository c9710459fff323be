# open-right-drawer as shipped, with a wrist that does not turn (docs/results/twenty-eighth-session/protocol.md, round 3)
# open-right-drawer: stages and examples (see docs/sim.md)
name: open-right-drawer
action: open-right-drawer
description: Pull the right drawer open by its handle.
rows:
- open-right-drawer
stages:
- name: at-handle
  description: the open gripper at the handle
  when:
  - near-handle right-drawer
- name: handle-grasped
  description: the handle held in the gripper
  when:
  - holding-handle right-drawer
- name: opened
  description: the right drawer open
  when:
  - holds (opened right-drawer)
mpc:
  wrist: fixed  # the twenty-eighth session's round 3: the hand keeps its start yaw in training and at test
