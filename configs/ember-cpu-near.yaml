# The nineteenth session's addendum-2 arm "near" (docs/results/nineteenth-session/protocol.md; not shipped):
# configs/ember-cpu-sites-pu.yaml with the reset's start left within ±1 cm of the item horizontally
# (reset_jitter_cm: 1.0, from 4.0), on the session's first cue run's pretraining:
#   ember-tamp train --skill grasp-from-desk --config configs/ember-cpu-near.yaml \
#       --run runs/s20/desk-near --pretrained-from runs/s20/desk-cue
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
max_trajectories: 120
reset_start: 1.0
grasp_items: 4
reset_jitter_cm: 1.0
head_data: skill
cue: rare-colour
classifier_priors:
  grasp-from-desk/around-object: 0.02
  grasp-from-desk/grasped: 0.02
