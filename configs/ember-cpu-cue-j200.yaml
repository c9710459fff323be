# The eighteenth session's second arm (docs/journal.md, "An eighteenth session"; not shipped):
# configs/ember-cpu-cue.yaml with ten times the updates per trajectory (J = 200, as
# configs/ember-cpu-j200.yaml gives the shipped configuration), on that run's pretraining:
#   ember-tamp train --skill grasp-from-desk --config configs/ember-cpu-cue-j200.yaml \
#       --run runs/s19/grasp-from-desk-cue-j200 --pretrained-from runs/s19/grasp-from-desk-cue
schedule: frozen-latent
pretrain_trajectories: 16
pretrain_updates: 1500
pretrain_batch: 16
hidden: 192
batch_size: 32
J: 200
q_actions: 8
mpc:
  fast: true
min_trajectories: 20
max_trajectories: 120
reset_start: 0.5
head_data: skill
cue: rare-colour
