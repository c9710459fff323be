# close-cabinet: stages and examples (see docs/sim.md)
name: close-cabinet
action: close-cabinet
description: Lower the cabinet's open door shut.
rows:
- close-cabinet
# The twenty-second session's arm R3 (not shipped unless it passes the shipping rule): the shipped
# close-cabinet with its reaching stage narrowed to 6 cm, where the training starts at the site leave
# the hand (3-8 cm). The shipped file:
# Two stages (since the twenty-second session): reach the open door's bar, the hand within
# 10 cm of it, where half of the training starts leave the arm; then shut the door. With one
# stage the skill shut the door from near the bar but never found its way there from home; a
# first stage at the handle itself (3 cm) never fired on the robot's own frames in the fourth
# training (docs/results.md, "A fourth training" and "A twenty-second session").
stages:
- name: reach
  description: the open hand within 6 cm of the open door's bar
  when:
  - near-handle cabinet 6
- name: closed
  description: the cabinet's door shut
  when:
  - shut cabinet
examples: examples-reach6
