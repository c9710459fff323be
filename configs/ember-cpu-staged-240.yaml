# The twenty-second session's resumed arms: configs/ember-cpu-staged.yaml to 240 trajectories, resumed on a copy of its
# 120-trajectory run (docs/results/twenty-second-session/protocol.md, addendum 9):
#   cp -r runs/s23/RUN runs/s23/RUN-240 && ember-tamp train --skill close-cabinet --config configs/ember-cpu-staged-240.yaml --run runs/s23/RUN-240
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
max_trajectories: 240
reset_start: 0.5
head_data: skill
