# The twenty-third session's arm O2 (docs/results/twenty-third-session/protocol.md): arm O1's
# configuration (configs/ember-cpu-solve.yaml), another draw of its randomness (draw: 1):
#   ember-tamp train --skill open-cabinet --skills docs/results/twenty-third-session/open-cabinet.yaml \
#       --config configs/ember-cpu-solve-draw1.yaml --run runs/s24/O2 --pretrained-from weights/ember.safetensors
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
draw: 1
reset_start: 1.0
reset_solve: 0.95
head_data: skill
reset_schedule:
- {after: 60, start: 1.0, jitter_cm: 4.0, height_cm: 8.0, solve: 0.7}
- {after: 120, start: 0.75, jitter_cm: 4.0, height_cm: 8.0, solve: 0.4}
- {after: 180, start: 0.5, jitter_cm: 4.0, height_cm: 8.0, solve: 0.0}
