# The forty-second session's arms CT0 and CT1 (protocol.md): skills/close-cabinet.yaml with a middle
# stage, the door tipped forward under 1.35 rad (it stays open at 1.48 and above and falls shut by
# its own weight from 1.45 and below: door-tip.txt). Its examples live apart from the shipped
# skill's (the stage names are shared):
#   ember-tamp examples --skill close-cabinet --skills docs/results/forty-second-session/close-cabinet-tipped.yaml \
#       --count 100 --staged 70 --wander 30
name: close-cabinet
action: close-cabinet
description: Lower the cabinet's open door shut.
examples: ../../../runs/s44/examples/close-cabinet-tipped
rows:
- close-cabinet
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
mpc:
  stop_frames: 5
  stage_rule: recheck
