# The twentieth session's Q2 arm "curriculum" (docs/results/twentieth-session/protocol.md; not shipped
# unless it passes the shipping rule): configs/ember-cpu-low.yaml (the open hand at an item) for the
# first 120 trajectories, then the starts moved back towards home by trajectory count (reset_schedule),
# to the issue's budget of 300, with the nineteenth session's three-stage grasp and its kept gripper:
#   ember-tamp train --skill grasp-from-desk --skills docs/results/nineteenth-session/skills-keep \
#       --config configs/ember-cpu-curriculum.yaml --run runs/s21/desk-curriculum --pretrained-from runs/s20/desk-cue
schedule: frozen-latent
pretrain_trajectories: 16
pretrain_updates: 1500
pretrain_batch: 16
hidden: 192
batch_size: 32
J: 20
q_actions: 8
mpc:
  fast: true
min_trajectories: 20
max_trajectories: 300
reset_start: 1.0
grasp_items: 4
reset_jitter_cm: 1.0
reset_height_cm: 1.0
head_data: skill
cue: rare-colour
reset_schedule:
- {after: 120, start: 1.0, jitter_cm: 2.0, height_cm: 3.0}
- {after: 180, start: 1.0, jitter_cm: 4.0, height_cm: 6.0}
- {after: 240, start: 0.5, jitter_cm: 4.0, height_cm: 8.0}

# Its draws (`--set draw=N`: 1, 2, 3; until the forty-fifth session each was a copy of this
# file with `draw: N` added, ember-cpu-curriculum-drawN.yaml).
# Draw 1: the twentieth session's arm Q5, 2 and 3 its arm Q6 (docs/results/twentieth-session/protocol.md): another draw of the skill phase on the same pretraining (is the validation score a draw?):
#   ember-tamp train --skill grasp-from-desk --skills docs/results/nineteenth-session/skills-keep \
#       --config configs/ember-cpu-curriculum.yaml --set draw=1 --run runs/s21/desk-curriculum-draw1 --pretrained-from runs/s20/desk-cue   # draw2, draw3 likewise
