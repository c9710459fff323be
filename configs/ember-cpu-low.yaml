# The nineteenth session's addendum-6 arm "low" (docs/results/nineteenth-session/protocol.md; not shipped):
# configs/ember-cpu-sites.yaml with the reset's start leaving the open hand at grasping height, within
# ±1 cm of an item (reset_jitter_cm: 1.0, reset_height_cm: 1.0, from 4 and 8), on the session's first cue
# run's pretraining:
#   ember-tamp train --skill grasp-from-desk --config configs/ember-cpu-low.yaml --run runs/s20/desk-low \
#       --pretrained-from runs/s20/desk-cue
# and the same with every stage rewarded by the recorded truth (a diagnosis):
#   python docs/results/true_stages.py runs/s20/desk-cue runs/s20/desk-true-low grasp-from-desk configs/ember-cpu-low.yaml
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
reset_height_cm: 1.0
head_data: skill
cue: rare-colour

# Its budget raised (`--set max_trajectories=300`; until the forty-fifth session a copy of this file,
# ember-cpu-low-300.yaml): the twentieth session's Q1 arm (docs/results/twentieth-session/protocol.md),
# the nineteenth session's low3-keep run resumed on a copy at its 120th trajectory (only the stopping
# rule differs, so it resumes):
#   cp -r runs/s20/desk-low3-keep runs/s21/desk-low3-keep-300
#   ember-tamp train --skill grasp-from-desk --skills docs/results/nineteenth-session/skills-keep \
#       --config configs/ember-cpu-low.yaml --set max_trajectories=300 --run runs/s21/desk-low3-keep-300
