# The forty-first session's arm OLH2: configs/ember-cpu-staged-draw2.yaml with the last stage's reward read by
# the grounding heads (`reward: grounding`; ours; docs/learning.md).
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
draw: 2
reward: grounding
