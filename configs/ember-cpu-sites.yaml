# The nineteenth session's Q2 arm "sites" (docs/results/nineteenth-session/protocol.md; not shipped):
# ember-cpu-cue.yaml with every training trajectory started where the reset motion leaves the
# arm (reset_start 1.0, from 0.5) and four items at the grasp's site (grasp_items: 4), on the
# session's first cue run's pretraining:
#   ember-tamp train --skill grasp-from-desk --config configs/ember-cpu-sites.yaml \
#       --run runs/s20/desk-sites --pretrained-from runs/s20/desk-cue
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

# Its budget raised (`--set max_trajectories=300`; until the forty-fifth session a copy of this file,
# ember-cpu-sites-300.yaml): the nineteenth session's addendum-5 arm, the true-stages run resumed on a
# copy at its 120th trajectory (docs/results/nineteenth-session/protocol.md; a diagnosis, not shipped):
#   cp -r runs/s20/desk-true-stages runs/s20/desk-true-stages-300
#   python docs/results/true_stages.py runs/s20/desk-cue runs/s20/desk-true-stages-300 grasp-from-desk \
#       configs/ember-cpu-sites.yaml --set max_trajectories=300
