# The nineteenth session's Q2 arm "sites-pu" (docs/results/nineteenth-session/protocol.md; not shipped):
# ember-cpu-cue-pu.yaml with every training trajectory started where the reset motion leaves the
# arm (reset_start 1.0, from 0.5) and four items at the grasp's site (grasp_items: 4), on the
# session's first cue run's pretraining:
#   ember-tamp train --skill grasp-from-desk --config configs/ember-cpu-sites-pu.yaml \
#       --run runs/s20/desk-sites-pu --pretrained-from runs/s20/desk-cue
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
head_data: skill
cue: rare-colour
classifier_priors:
  grasp-from-desk/around-object: 0.02
  grasp-from-desk/grasped: 0.02

# Its budget raised (`--set max_trajectories=300`; until the forty-fifth session a copy of this file,
# ember-cpu-sites-pu-300.yaml): the nineteenth session's addendum-2 arm "sites-pu to 300", resumed on a
# copy of that run at its 120th trajectory (docs/results/nineteenth-session/protocol.md; not shipped):
#   cp -r runs/s20/desk-sites-pu runs/s20/desk-sites-pu-300
#   ember-tamp train --skill grasp-from-desk --config configs/ember-cpu-sites-pu.yaml --set max_trajectories=300 \
#       --run runs/s20/desk-sites-pu-300
