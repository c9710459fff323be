# open-cabinet as shipped, with a wrist that does not turn (docs/results/twenty-eighth-session/protocol.md, round 3)
# open-cabinet: stages and examples (see docs/sim.md)
name: open-cabinet
action: open-cabinet
description: Lift the cabinet's door open by its handle.
rows:
- open-cabinet
stages:
- name: at-handle
  description: the open gripper at the handle
  when:
  - near-handle cabinet
- name: handle-grasped
  description: the handle held in the gripper
  when:
  - holding-handle cabinet
- name: opened
  description: the cabinet open
  when:
  - holds (opened cabinet)
mpc:
  wrist: fixed  # the twenty-eighth session's round 3: the hand keeps its start yaw in training and at test
