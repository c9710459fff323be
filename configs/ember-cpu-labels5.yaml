# configs/ember-cpu-labels.yaml with five queries per trajectory (docs/results/twenty-fourth-session/protocol.md, addendum 6).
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
head_data: skill
label_queries: 5

# Its draws (`--set draw=N`: 1; until the forty-fifth session each was a copy of this
# file with `draw: N` added, ember-cpu-labels5-drawN.yaml).
# Draw 1: the twenty-fourth session's addendum 6, and the thirty-fifth session's control.
