# The twentieth session's Q6 arm (docs/results/twentieth-session/protocol.md): the shipped grasp-from-desk's
# configuration (configs/ember-cpu-curriculum.yaml) with another draw of its skill phase (draw: 2; the
# pretraining is the same run's): is its validation score a draw?
#   ember-tamp train --skill grasp-from-desk --skills docs/results/nineteenth-session/skills-keep \
#       --config configs/ember-cpu-curriculum-draw2.yaml --run runs/s21/desk-curriculum-draw2 --pretrained-from runs/s20/desk-cue
draw: 2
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
