# The forty-first session's insert-marker arms (docs/results/forty-first-session/protocol.md; not
# shipped unless they pass its rule): the twenty-third session's insert-marker curriculum
# (configs/ember-cpu-insert.yaml: starts over the holder, moved out as training goes) with the
# gripper memory (`grip_memory: true`, the thirty-sixth session's: the Q-functions and value heads
# read z and the robot's gripper command last executed). Run with the session's skill file, whose
# gripper command persists (`gripper_keep: 0.9`):
#   ember-tamp examples --skill insert-marker --count 100
#   ember-tamp train --skill insert-marker --config configs/ember-cpu-insert-grip.yaml --run RUN \
#       --skills docs/results/forty-first-session/insert-marker.yaml --pretrained-from weights/ember.safetensors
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
reset_jitter_cm: 0.5
head_data: skill
grip_memory: true
reset_schedule:
- {after: 60, start: 1.0, jitter_cm: 1.5, height_cm: 8.0}
- {after: 120, start: 0.75, jitter_cm: 3.0, height_cm: 8.0}
- {after: 180, start: 0.5, jitter_cm: 4.0, height_cm: 8.0}

# Its draws (`--set draw=N`: 1; until the forty-fifth session each was a copy of this
# file with `draw: N` added, ember-cpu-insert-grip-drawN.yaml).
# Draw 1: the forty-first session's arm IG1 (docs/results/forty-first-session/protocol.md).
