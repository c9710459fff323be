# The twenty-second session's arm R1 (docs/journal.md, "A twenty-second session"): close-cabinet
# with a reaching first stage (docs/results/twenty-second-session/skills/close-cabinet.yaml), its
# training starts spread along the way from home to the door. The shipped recipe
# (configs/ember-cpu-staged.yaml) but for the starts: 70 % stop the reset's approach after a
# uniformly drawn share of its path (reset_path 0: anywhere from home to the site), 30 % at home.
#   ember-tamp examples --skill close-cabinet --skills runs/s23/skills-reach --count 100 --staged 70 --wander 30
#   ember-tamp train --skill close-cabinet --skills runs/s23/skills-reach --config configs/ember-cpu-reach.yaml \
#       --run runs/s23/reach-path --pretrained-from runs/s23/reach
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
reset_start: 0.7
reset_path: 0.0
head_data: skill

# Its draws (`--set draw=N`: 1; until the forty-fifth session each was a copy of this
# file with `draw: N` added, ember-cpu-reach-drawN.yaml).
# Draw 1: the forty-second session's arms CP1 and CR1 (docs/results/forty-second-session/protocol.md,
# addendum 4). The shipped close-cabinet is CR1, with that session's skill file where the door tips
# (docs/journal.md, "A forty-third session"):
#   ember-tamp train --skill close-cabinet --skills docs/results/forty-second-session/close-cabinet-tipped.yaml \
#       --config configs/ember-cpu-reach.yaml --set draw=1 --run runs/s44/CR1 --pretrained-from weights/ember.safetensors

# Its budget raised (`--set max_trajectories=240`; until the forty-fifth session a copy of this file,
# ember-cpu-reach-240.yaml): the twenty-second session's resumed arms, on a copy of each 120-trajectory
# run (docs/results/twenty-second-session/protocol.md, addendum 9):
#   cp -r runs/s23/RUN runs/s23/RUN-240 && ember-tamp train --skill close-cabinet --config configs/ember-cpu-reach.yaml \
#       --set max_trajectories=240 --run runs/s23/RUN-240
