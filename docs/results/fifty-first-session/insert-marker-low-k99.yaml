# insert-marker with a stage low over the cup: the fifty-first session's arms (protocol.md beside
# this file). The forty-first session's skill file (gripper_keep 0.9) with one more stage.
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
- name: low-over-holder
  description: the upright marker in the gripper low over the holder, its lower end at most 2 cm above
    the cup's rim
  when:
  - over holder 7
- name: inserted
  description: the marker standing in the holder
  when:
  - holds (inserted ?)
# The paper scripts the marker's re-orientation and runs it right before this skill.
prelude: reorient-marker
mpc:
  stage_rule: recheck  # the stage read afresh every frame (docs/results.md, "A thirty-eighth session")
  gripper_keep: 0.99  # addendum 1: the command kept longer
