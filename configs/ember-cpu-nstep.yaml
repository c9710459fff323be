# configs/ember-cpu-staged.yaml (the shipped recipe) with Eq. 4's targets backed up over five of a
# window's steps at once (`n_step: 5`, docs/learning.md): the thirty-fifth session's arms PN0 and
# CN0 (docs/journal.md, "A thirty-fifth session"); `--set draw=1`, PN1 and CN1.
#   ember-tamp train --skill place-in-cabinet --config configs/ember-cpu-nstep.yaml --run runs/s37/PN0 \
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
n_step: 5

# Its draws (`--set draw=N`: 1; until the forty-fifth session each was a copy of this
# file with `draw: N` added, ember-cpu-nstep-drawN.yaml).
# Draw 1: the thirty-fifth session's arms PN1 and CN1 (docs/journal.md, "A thirty-fifth session"):
#   ember-tamp train --skill place-in-cabinet --config configs/ember-cpu-nstep.yaml --set draw=1 --run runs/s37/PN1 \
#       --pretrained-from weights/ember.safetensors
