# The twenty-second session's arm R2-draw3 (docs/results/twenty-second-session/protocol.md, addendum 11): the
# recipe of the shipped close-cabinet (configs/ember-cpu-staged.yaml, the reaching stage of skills/)
# with another draw of its skill phase (draw: 3) on the same pretraining:
#   ember-tamp train --skill close-cabinet --config configs/ember-cpu-staged-draw3.yaml \
#       --run runs/s23/reach-draw3 --pretrained-from runs/s23/reach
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
draw: 3
