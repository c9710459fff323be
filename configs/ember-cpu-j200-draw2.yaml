# The thirty-ninth session's arm J2 (docs/results/thirty-ninth-session/protocol.md, addendum 6): the
# recipe of the shipped open-right-drawer (configs/ember-cpu-j200.yaml, ten times the updates per
# trajectory) drawn again (draw: 2) in today's scene, on the shipped weights' shared model:
#   ember-tamp examples --skill open-right-drawer --count 100 --staged 70 --wander 30
#   ember-tamp train --skill open-right-drawer --config configs/ember-cpu-j200-draw2.yaml --run runs/s41/J2 \
#       --pretrained-from weights/ember.safetensors \
#       --skills docs/results/thirty-ninth-session/open-right-drawer-advance.yaml
schedule: frozen-latent
pretrain_trajectories: 16
pretrain_updates: 1500
pretrain_batch: 16
hidden: 192
batch_size: 32
J: 200
q_actions: 8
mpc:
  fast: true
min_trajectories: 20
max_trajectories: 120
draw: 2
reset_start: 0.5
head_data: skill
