# An experiment, not the shipped weights (docs/results.md, "A longer close-right-drawer"): the
# fourth training's configuration (configs/ember-cpu-staged.yaml, which trained
# weights/ember.safetensors) with a larger trajectory budget, used to resume one skill,
# close-right-drawer, on a copy of that run after its 14 skills had stopped at 120:
#   cp -r runs/ember-staged runs/ember-fifth
#   ember-tamp train --skill close-right-drawer --config configs/ember-cpu-staged-longer.yaml --run runs/ember-fifth
# (stopped by hand at 213 trajectories).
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
max_trajectories: 240
reset_start: 0.5
head_data: skill
