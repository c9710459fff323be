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
# The skill works on its last stage alone (since the thirty-ninth session; its shipped networks
# were trained with all three stages, and a retraining still trains the first two's heads): their
# classifiers miss the robot's own frames (`at-handle` 10 %, `handle-grasped` 4 % of those where
# they hold), so the staged skill sat on its reaching stage; on fresh validation seeds its
# `opened` Q-function from the first frame opened 17 of 40 against 3 (docs/journal.md, "A
# thirty-ninth session").
mpc:
  stage_rule: recheck  # the stage read afresh every frame (docs/journal.md, "A thirty-eighth session")
  skip_stages: [at-handle, handle-grasped]
  L: 3  # Eq. 5 scores V three predicted steps ahead, not five (docs/journal.md, "A forty-third session")
  m0: 500  # Eq. 5 draws 500 candidate sequences, not 150 (docs/journal.md, "A forty-fourth session")
