# The twenty-third session's open-cabinet arms (docs/results/twenty-third-session/protocol.md; not
# shipped unless they pass the shipping rule): the shipped recipe (configs/ember-cpu-staged.yaml)
# with a reverse curriculum from the goal. A start first goes part way through the scripted
# solution (reset_solve: the hand takes the handle and lifts the door along its arc; none of its
# actions enter D), for a uniformly drawn share of its steps up to 95 %, later up to 70 % and 40 %,
# then the shipped starts (half at the handle, half at home). Random motion with a kept gripper
# opens the door from 80 % of the way in 1 of 30 probes, 95 % in 1 of 10, 50 % in none
# (docs/results/solve_probe.py; 5 of 30, 5 of 10 and none with the wrist turning ±0.2 rad a step,
# the probe's first version); from the shipped starts it never has.
#   ember-tamp examples --skill open-cabinet --count 100 --staged 70 --wander 30
#   ember-tamp train --skill open-cabinet --skills docs/results/twenty-third-session/open-cabinet.yaml \
#       --config configs/ember-cpu-solve.yaml --run runs/s24/O1 --pretrained-from weights/ember.safetensors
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
reset_start: 1.0
reset_solve: 0.95
head_data: skill
reset_schedule:
- {after: 60, start: 1.0, jitter_cm: 4.0, height_cm: 8.0, solve: 0.7}
- {after: 120, start: 0.75, jitter_cm: 4.0, height_cm: 8.0, solve: 0.4}
- {after: 180, start: 0.5, jitter_cm: 4.0, height_cm: 8.0, solve: 0.0}

# Its draws (`--set draw=N`: 1; until the forty-fifth session each was a copy of this
# file with `draw: N` added, ember-cpu-solve-drawN.yaml).
# Draw 1: the twenty-third session's arm O2 (docs/results/twenty-third-session/protocol.md).
