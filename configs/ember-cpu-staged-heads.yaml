# The forty-first session's arm OLH0: configs/ember-cpu-staged.yaml with the last stage's reward read by the
# grounding heads (`reward: grounding`; ours; docs/learning.md).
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
reward: grounding

# Its draws (`--set draw=N`: 1, 2, 3; until the forty-fifth session each was a copy of this
# file with `draw: N` added, ember-cpu-staged-heads-drawN.yaml).
# Draw 1: the forty-first session's arms OLH1, OLH2 and OLH3 (draws 1-3), and the forty-second's CH1.
