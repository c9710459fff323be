# close-cabinet: stages and examples (see docs/sim.md)
name: close-cabinet
action: close-cabinet
description: Lower the cabinet's open door shut.
rows:
- close-cabinet
# Two stages: reach the open door's bar (the hand within 10 cm of it, where half of the
# training starts leave it), then shut the door (docs/results.md, "A twenty-second session").
stages:
- name: reach
  description: the open hand within 10 cm of the open door's bar
  when:
  - near-handle cabinet 10
- name: closed
  description: the cabinet's door shut
  when:
  - shut cabinet
examples: examples-reach
