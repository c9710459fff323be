# configs/ember-cpu-truth.yaml (the twenty-sixth session's diagnostic: a perfect success classifier,
# `reward: truth`, privileged, never shipped) with Eq. 4's targets backed up over five of a window's
# steps (`n_step: 5`): the thirty-fifth session's arm TP5 (docs/journal.md, "A thirty-fifth session").
#   ember-tamp train --skill place-in-cabinet --config configs/ember-cpu-truth-nstep.yaml --run runs/s37/TP5 \
#       --pretrained-from weights/ember.safetensors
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
reward: truth
n_step: 5

# Its draws (`--set draw=N`: 1, 2; until the forty-fifth session each was a copy of this
# file with `draw: N` added, ember-cpu-truth-nstep-drawN.yaml).
# Draw 1: the thirty-fifth session's arm TP5-1, draw 2 its TP5-2:
#   bash docs/results/thirty-fifth-session/train.sh place-in-cabinet TP5-1 configs/ember-cpu-truth-nstep.yaml 1
