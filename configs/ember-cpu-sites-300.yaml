# The nineteenth session's addendum-5 arm (docs/results/nineteenth-session/protocol.md; a diagnosis, not
# shipped): configs/ember-cpu-sites.yaml with the issue's budget, 300 trajectories, for the true-stages
# run resumed on a copy at its 120th trajectory (only the stopping rule differs):
#   cp -r runs/s20/desk-true-stages runs/s20/desk-true-stages-300
#   python docs/results/true_stages.py runs/s20/desk-cue runs/s20/desk-true-stages-300 grasp-from-desk configs/ember-cpu-sites-300.yaml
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
