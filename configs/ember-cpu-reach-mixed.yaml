# The forty-second session's arm CM0 (docs/results/forty-second-session/protocol.md, addendum 5;
# not shipped unless it passes the session's rule): close-cabinet's way from home and its closing
# from the bar, in one mixture of starts. The shipped recipe (configs/ember-cpu-staged.yaml, half
# the starts at the site) learned the closing and seldom the way from home; starts spread along
# the whole way (configs/ember-cpu-reach.yaml) taught two of four draws the way (the hand at the
# bar from home in 7 and 8 of 10 traces) and the closing seldom. Here four in five starts stop the
# reset's approach after a uniformly drawn share of its path between 40 % and all of it
# (reset_path 0.4), the fifth at home.
#   ember-tamp train --skill close-cabinet --config configs/ember-cpu-reach-mixed.yaml \
#       --run runs/s44/CM0 --pretrained-from weights/ember.safetensors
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
reset_start: 0.8
reset_path: 0.4
head_data: skill

# Its draws (`--set draw=N`: 1; until the forty-fifth session each was a copy of this
# file with `draw: N` added, ember-cpu-reach-mixed-drawN.yaml).
# Draw 1: the forty-second session's arm CM1 (addendum 5).
