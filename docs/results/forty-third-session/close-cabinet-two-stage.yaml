# skills/close-cabinet.yaml as shipped before the forty-third session (two stages, the paper's five-step
# search), with which that session's measure 0 and measure 4 ran last session's draws CP1 and CM1 and
# measures 1-3 the skill then shipped (docs/results/forty-third-session/protocol.md).
# close-cabinet: stages and examples (see docs/sim.md)
name: close-cabinet
action: close-cabinet
description: Lower the cabinet's open door shut.
rows:
- close-cabinet
# Two stages (since the twenty-second session): reach the open door's bar, the hand within
# 10 cm of it, where half of the training starts leave the arm; then shut the door. With one
# stage the skill shut the door from near the bar but never found its way there from home; a
# first stage at the handle itself (3 cm) never fired on the robot's own frames in the fourth
# training (docs/results.md, "A fourth training" and "A twenty-second session").
stages:
- name: reach
  description: the open hand within 10 cm of the open door's bar
  when:
  - near-handle cabinet 10
- name: closed
  description: the cabinet's door shut
  when:
  - shut cabinet
# Done when the last stage's classifier fires on 5 frames running, not on one (ours; the paper
# stops at the first): it fired a few frames before the door or drawer was shut and fell back.
# Suggested by the test trials, then checked on validation trials nothing had seen (docs/results.md,
# "A twenty-fifth session"); in training it also decides the trajectory's believed success, and so
# the target success rate.
mpc:
  stop_frames: 5
  stage_rule: recheck  # the stage read afresh every frame (docs/results.md, "A thirty-eighth session")
