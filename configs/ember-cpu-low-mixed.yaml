# The nineteenth session's addendum-12 arm "low-keep, mixed starts" (docs/results/nineteenth-session/protocol.md;
# not shipped): configs/ember-cpu-low.yaml with half the training trajectories from home (reset_start 0.5):
#   ember-tamp train --skill grasp-from-desk --skills docs/results/nineteenth-session/skills-keep2 \
#       --config configs/ember-cpu-low-mixed.yaml --run runs/s20/desk-low-keep-mixed --pretrained-from runs/s20/desk-cue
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
reset_start: 0.5
grasp_items: 4
reset_jitter_cm: 1.0
reset_height_cm: 1.0
head_data: skill
cue: rare-colour
