# The configuration that trained weights/ember.safetensors: the fourth training of docs/results.md
# ("A fourth training"), the first training's configuration
# (configs/ember-cpu.yaml) with the heads learning on each skill's own trajectories, as the
# paper trains them, and, outside this file, 70 of the open and close skills' 100 final-stage
# examples staged where those skills' own trajectories go (the other 30 the oracle's and --wander's):
#   ember-tamp examples --skill NAME --count 100 --staged 70 --wander 30  # the three open and three close skills
#   ember-tamp examples --skill NAME --count 100                # the other eight, as shipped
#   ember-tamp train --all --config configs/ember-cpu-staged.yaml --run runs/ember-staged \
#       --pretrained-from runs/ember-noise                      # (or without it: its own pretraining)
# Two skills were then trained again with this same file on that run's pretraining and chosen
# on validation objects ("A seventh session"); their heads and f_T replace the fourth training's:
#   ember-tamp train --skill open-left-drawer --config configs/ember-cpu-staged.yaml --run runs/open-control \
#       --pretrained-from runs/ember-staged
#   ember-tamp train --skill open-right-drawer --config configs/ember-cpu-staged.yaml --run runs/open-control
#   ember-tamp train --skill close-right-drawer --config configs/ember-cpu-staged.yaml --run runs/retrain-a \
#       --pretrained-from runs/ember-staged
#   ember-tamp train --skill place-in-right-drawer --config configs/ember-cpu-staged.yaml --run runs/retrain-a
#   ember-tamp export --run runs/ember-staged --skills-from runs/open-control:open-left-drawer \
#       --skills-from runs/retrain-a:close-right-drawer --out weights/ember.safetensors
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
