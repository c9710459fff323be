# The twenty-third session's arm O4: configs/ember-cpu-solve-mixed.yaml (arm O3), another draw:
#   ember-tamp train --skill open-cabinet --skills docs/results/twenty-third-session/open-cabinet.yaml \
#       --config configs/ember-cpu-solve-mixed-draw1.yaml --run runs/s24/O4 --pretrained-from weights/ember.safetensors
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
reset_start: 0.75
reset_solve: 0.95
head_data: skill
