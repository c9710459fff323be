# The fifty-second session's addendum-7 file (protocol.md): addendum 3's, the release decided by the candidates' split.
# insert-marker: stages and examples (see docs/sim.md)
name: insert-marker
action: insert-marker
description: Insert a marker into the marker holder in the left drawer. The marker starts in the gripper,
  upright (the scripted re-orientation runs before).
rows:
- insert-marker
stages:
- name: over-holder
  description: the upright marker in the gripper above the holder
  when:
  - over holder
- name: inserted
  description: the marker standing in the holder
  when:
  - holds (inserted ?)
# The paper scripts the marker's re-orientation and runs it right before this skill.
prelude: reorient-marker
mpc:
  stage_rule: recheck  # the stage read afresh every frame (docs/results.md, "A thirty-eighth session")
  gripper_keep: 0.9  # the forty-first session's arms: the robot's gripper command persists
  gripper_latch: true  # the fifty-second session: once the hand has let go it stays open
  release_steps: 5  # the fifty-second session (addendum 3): the skill ends five steps after it let go
  gripper: split  # addendum 7: open now when the best letting-go candidate outscores the best holding one (test time)
