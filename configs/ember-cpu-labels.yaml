# The shipped recipe (configs/ember-cpu-staged.yaml) with one query per trajectory: after each
# skill-phase trajectory a person is shown its last frame and says which of the skill's stages
# hold there; frames said to hold a stage join that stage's Eq. 3 positives beside its example
# images (`label_queries`, ours, after VICE-RAQ; docs/learning.md). The twenty-fourth session of
# docs/journal.md trains with it:
#   ember-tamp train --skill place-in-cabinet --config configs/ember-cpu-labels.yaml --run runs/s25/P1 \
#       --pretrained-from runs/s25/P0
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
label_queries: 1

# Its draws (`--set draw=N`: 1, 2; until the forty-fifth session each was a copy of this
# file with `draw: N` added, ember-cpu-labels-drawN.yaml).
# Draw 1: the twenty-fourth session's addendum 3, 2 its addendum 5 (docs/results/twenty-fourth-session/protocol.md).
