# The twenty-second session's arm R2-draw1 (docs/results/twenty-second-session/protocol.md): the recipe
# that shipped close-cabinet with its reaching stage (configs/ember-cpu-staged.yaml), another draw of
# its skill phase (draw: 1) on the same pretraining: is its validation score a draw?
#   ember-tamp train --skill close-cabinet --config configs/ember-cpu-staged-draw1.yaml \
#       --run runs/s23/reach-draw1 --pretrained-from runs/s23/reach
# and, with --skills runs/s23/skills-ladder (docs/results/twenty-second-session/skills-ladder), the
# ladder arm's second draw, --run runs/s23/ladder-draw1; with --skills runs/s23/skills-reach6
# (docs/results/twenty-second-session/skills-reach6), R3-draw1, --run runs/s23/reach6-draw1.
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
draw: 1
