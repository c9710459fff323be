# The twentieth session's Q1 arm (docs/results/twentieth-session/protocol.md; not shipped unless it
# passes the shipping rule): configs/ember-cpu-low.yaml with the issue's budget, 300 trajectories, for
# the nineteenth session's low3-keep run resumed on a copy at its 120th trajectory (only the stopping
# rule differs):
#   cp -r runs/s20/desk-low3-keep runs/s21/desk-low3-keep-300
#   ember-tamp train --skill grasp-from-desk --skills docs/results/nineteenth-session/skills-keep \
#       --config configs/ember-cpu-low-300.yaml --run runs/s21/desk-low3-keep-300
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
