# configs/ember-cpu-solve-grasp.yaml with one query per trajectory (label_queries: 1, as configs/ember-cpu-labels.yaml):
# the twenty-fourth session's round 4 (docs/results/twenty-fourth-session/protocol.md, addendum 4).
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
reset_start: 0.75
reset_solve: 0.95
head_data: skill
grasp_items: 4
label_queries: 1
