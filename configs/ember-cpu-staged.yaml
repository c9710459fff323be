# The configuration that trained weights/ember.safetensors: the fourth training of docs/results.md
# ("A fourth training"), the first training's configuration
# (configs/ember-cpu.yaml) with the heads learning on each skill's own trajectories, as the
# paper trains them, and, outside this file, 70 of the open and close skills' 100 final-stage
# examples staged where those skills' own trajectories go (the other 30 the oracle's and --wander's):
#   ember-tamp examples --skill NAME --count 100 --staged 70 --wander 30  # the three open and three close skills
#   ember-tamp examples --skill NAME --count 100                # the other eight, as shipped
#   ember-tamp train --all --config configs/ember-cpu-staged.yaml --run runs/ember-staged \
#       --pretrained-from runs/ember-noise                      # (or without it: its own pretraining)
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
