# Draw 2 of configs/ember-cpu-truth-nstep.yaml (`reward: truth`, privileged, never shipped): the
# thirty-fifth session's arm TP5-2 (docs/results.md, "A thirty-fifth session").
#   bash docs/results/thirty-fifth-session/train.sh place-in-cabinet TP5-2 configs/ember-cpu-truth-nstep-draw2.yaml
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
reward: truth
n_step: 5
draw: 2
