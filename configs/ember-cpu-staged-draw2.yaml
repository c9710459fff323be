# The twenty-second session's arm R2-draw2 (docs/results/twenty-second-session/protocol.md): the recipe
# that shipped close-cabinet with its reaching stage (configs/ember-cpu-staged.yaml), another draw of
# its skill phase (draw: 2) on the same pretraining: is its validation score a draw?
#   ember-tamp train --skill close-cabinet --config configs/ember-cpu-staged-draw2.yaml \
#       --run runs/s23/reach-draw2 --pretrained-from runs/s23/reach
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
draw: 2
