# The forty-second session's arm CS0 (docs/results/forty-second-session/protocol.md, addendum 2;
# not shipped unless it passes the session's rule): configs/ember-cpu-staged.yaml with three in
# four starts at the site and, from there, part way through the scripted solution (reset_solve:
# close-cabinet's hand takes the bar and lowers the door along its arc; none of its actions enter
# D) for a uniformly drawn share of its steps up to half, where the door is still above or near
# where it tips (1.45 rad); the other quarter at home.
#   ember-tamp train --skill close-cabinet --skills docs/results/forty-second-session/close-cabinet-tipped.yaml \
#       --config configs/ember-cpu-staged-solve.yaml --run runs/s44/CS0 --pretrained-from weights/ember.safetensors
# CS1 is the same with draw: 1 (configs/ember-cpu-staged-solve.yaml --set draw=1).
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
reset_start: 0.75
reset_solve: 0.5
head_data: skill

# Its draws (`--set draw=N`: 1; until the forty-fifth session each was a copy of this
# file with `draw: N` added, ember-cpu-staged-solve-drawN.yaml).
# Draw 1: the forty-second session's arm CS1 (addendum 2).
