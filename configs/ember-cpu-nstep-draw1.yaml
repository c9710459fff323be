# configs/ember-cpu-staged.yaml (the shipped recipe) with Eq. 4's targets backed up over five of a
# window's steps at once (`n_step: 5`, docs/learning.md): the thirty-fifth session's arms PN1 and
# CN1 (docs/results.md, "A thirty-fifth session"); draw 1 of configs/ember-cpu-nstep.yaml.
#   ember-tamp train --skill place-in-cabinet --config configs/ember-cpu-nstep-draw1.yaml --run runs/s37/PN1 \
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
draw: 1
