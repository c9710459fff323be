# close-cabinet: stages and examples (see docs/sim.md)
name: close-cabinet
action: close-cabinet
description: Lower the cabinet's open door shut.
rows:
- close-cabinet
# Three stages (since the forty-third session): reach the open door's bar, the hand within 10 cm
# of it; tip the door forward under 1.35 rad, past where it stays open (it stays at 1.48 and
# above and falls shut by its own weight from 1.45 and below); then shut. The reaching stage came
# in the twenty-second session: with one stage the skill shut the door from near the bar but
# never found its way there from home, and a first stage at the handle itself (3 cm) never fired
# on the robot's own frames in the fourth training. The networks are the forty-second session's
# draw CR1 (configs/ember-cpu-reach.yaml --set draw=1: 70 % of the training starts stopped anywhere
# along the reset's approach from home), chosen on validation with a three-step search below
# (docs/journal.md, "A fourth training", "A twenty-second session", "A forty-second session"
# and "A forty-third session").
stages:
- name: reach
  description: the open hand within 10 cm of the open door's bar
  when:
  - near-handle cabinet 10
- name: tipped
  description: the door tipped forward, under 1.35 rad, past where it stays open
  when:
  - below cabinet 1.35
- name: closed
  description: the cabinet's door shut
  when:
  - shut cabinet
# Done when the last stage's classifier fires on 5 frames running, not on one (ours; the paper
# stops at the first): it fired a few frames before the door or drawer was shut and fell back.
# Suggested by the test trials, then checked on validation trials nothing had seen (docs/journal.md,
# "A twenty-fifth session"); in training it also decides the trajectory's believed success, and so
# the target success rate.
mpc:
  stop_frames: 5
  stage_rule: recheck  # the stage read afresh every frame (docs/journal.md, "A thirty-eighth session")
  L: 3  # Eq. 5 scores V three predicted steps ahead, not five (docs/journal.md, "A forty-third session")
