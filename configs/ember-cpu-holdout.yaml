# configs/ember-cpu-staged.yaml (the shipped recipe) with Eq. 4's reward read on frames its
# classifier never trained against (`reward_holdout`, docs/learning.md) and the issue's budget of
# 300 trajectories: the thirty-fourth session's arm HO0 (docs/journal.md, "A thirty-fourth
# session"); `--set draw=1`, HO1.
#   ember-tamp train --skill close-left-drawer --config configs/ember-cpu-holdout.yaml --run runs/s36/HO0 \
#       --pretrained-from runs/s35/CL0      # that run's pretraining: the one CL0 trained on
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
reset_start: 0.5
head_data: skill
reward_holdout: true

# Its draws (`--set draw=N`: 1; until the forty-fifth session each was a copy of this
# file with `draw: N` added, ember-cpu-holdout-drawN.yaml).
# Draw 1: the thirty-fourth session's arm HO1, on runs/s35/CL1's pretraining.
