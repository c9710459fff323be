# close-cabinet: stages and examples (see docs/sim.md)
name: close-cabinet
action: close-cabinet
description: Lower the cabinet's open door shut.
rows:
- close-cabinet
# The twenty-second session's ladder arm: two reaching stages, the open hand within 35 cm and
# then within 10 cm of the open door's bar (home is 63 cm from it), then shut the door
# (docs/results.md, "A twenty-second session").
stages:
- name: toward
  description: the open hand within 35 cm of the open door's bar
  when:
  - near-handle cabinet 35
- name: reach
  description: the open hand within 10 cm of the open door's bar
  when:
  - near-handle cabinet 10
- name: closed
  description: the cabinet's door shut
  when:
  - shut cabinet
examples: examples-ladder
