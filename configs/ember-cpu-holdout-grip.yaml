# The thirty-sixth session's arms (docs/results/thirty-sixth-session/protocol.md, addendum 5): the
# gripper memory (configs/ember-cpu-grip.yaml) with Eq. 4's reward read on the skill's trajectories its
# classifier never trained against (`reward_holdout: true`, the thirty-fourth session's option).
#   ember-tamp train --skill place-in-cabinet --config THIS --run runs/s38/ARM --pretrained-from weights/ember.safetensors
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
grip_memory: true
reward_holdout: true

# Its draws (`--set draw=N`: 1; until the forty-fifth session each was a copy of this
# file with `draw: N` added, ember-cpu-holdout-grip-drawN.yaml).
# Draw 1: the thirty-sixth session's arm HG1 (addendum 5).
