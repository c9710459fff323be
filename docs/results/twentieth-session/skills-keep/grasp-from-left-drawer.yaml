# grasp-from-left-drawer as the nineteenth session's low3-keep grasp-from-desk: a middle stage, the
# item held before it is lifted, and the robot's gripper command kept as the place skills keep it
# (mpc.gripper_keep): the twentieth session's Q4 (docs/results/twentieth-session/protocol.md; not
# shipped unless it passes the shipping rule)
name: grasp-from-left-drawer
action: grasp-from-left-drawer
description: Pick up one object from the open left drawer (alone, or in a clutter of three), not from
  its corners.
rows:
- grasp-from-left-drawer/single
- grasp-from-left-drawer/clutter
stages:
- name: around-object
  description: the open gripper around an object at the left drawer
  when:
  - around-item left-drawer
- name: held
  description: an object held in the closed gripper (lifted or not)
  when:
  - holds (in ? robot)
- name: grasped
  description: an object held in the closed gripper, lifted
  when:
  - holds (in ? robot)
  - lifted
examples: ../../../../runs/s21/held-examples/grasp-from-left-drawer   # ember-tamp examples --skill grasp-from-left-drawer --skills docs/results/twentieth-session/skills-keep --count 100
mpc:
  gripper_keep: 0.97  # the robot's gripper command persists (docs/results.md, "A sixteenth session")
