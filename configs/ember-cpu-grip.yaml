# The thirty-sixth session's arms (docs/results/thirty-sixth-session/protocol.md, addendum 1): the
# shipped recipe with the gripper memory (`grip_memory: true`: the Q-functions and value heads read z
# and the robot's gripper command last executed; f_T and the classifiers read z alone; ours).
#   ember-tamp train --skill place-in-cabinet --config THIS --run runs/s38/ARM --pretrained-from weights/ember.safetensors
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
grip_memory: true

# Its draws (`--set draw=N`: 1, 2, 3; until the forty-fifth session each was a copy of this
# file with `draw: N` added, ember-cpu-grip-drawN.yaml).
# Draw 1: the thirty-sixth session's arms GP1, GR1 and GLD1; 2 and 3 the thirty-seventh session's measure 6
# (docs/results/thirty-seventh-session/protocol.md, addendum 9). The shipped place-in-right-drawer is draw 1's
# GR1 (docs/journal.md, "A thirty-sixth session", 6):
#   ember-tamp examples --skill place-in-right-drawer --count 100
#   ember-tamp train --skill place-in-right-drawer --config configs/ember-cpu-grip.yaml --set draw=1 --run runs/s38/GR1 \
#       --pretrained-from weights/ember.safetensors
#   ember-tamp export --run weights/ember.safetensors --skills-from runs/s38/GR1:place-in-right-drawer --out W
#   ember-tamp calibrate --weights W
