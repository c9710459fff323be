# The nineteenth session's addendum-2 arm "sites-pu to 300" (docs/results/nineteenth-session/protocol.md;
# not shipped): configs/ember-cpu-sites-pu.yaml with the issue's budget, 300 trajectories (only the
# stopping rule differs, so it resumes a copy of that run at its 120th trajectory):
#   cp -r runs/s20/desk-sites-pu runs/s20/desk-sites-pu-300
#   ember-tamp train --skill grasp-from-desk --config configs/ember-cpu-sites-pu-300.yaml --run runs/s20/desk-sites-pu-300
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
head_data: skill
cue: rare-colour
classifier_priors:
  grasp-from-desk/around-object: 0.02
  grasp-from-desk/grasped: 0.02
