# configs/ember-cpu-path.yaml with one query per trajectory (label_queries: 1): the twenty-fourth
# session's round 7 (docs/results/twenty-fourth-session/protocol.md, addendum 8).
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
head_data: skill
reset_schedule:
- {after: 60, start: 1.0, jitter_cm: 4.0, height_cm: 8.0, path: 0.6}
- {after: 120, start: 1.0, jitter_cm: 4.0, height_cm: 8.0, path: 0.3}
- {after: 180, start: 0.8, jitter_cm: 4.0, height_cm: 8.0, path: 0.0}
- {after: 240, start: 0.5, jitter_cm: 4.0, height_cm: 8.0, path: 0.0}
label_queries: 1
