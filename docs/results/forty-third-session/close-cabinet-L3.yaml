# The forty-third session's arms CL3-2..5 (protocol.md, addendum 7): the shipped close-cabinet's
# stages and search (skills/close-cabinet.yaml since this session, L: 3) with last session's
# tipped examples, for training new draws with the three-step search in their own exploration.
# The examples (not committed) are made as last session made them:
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
  L: 3
