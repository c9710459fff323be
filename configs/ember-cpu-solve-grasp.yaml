# The twenty-third session's grasp arms G-left and G-right (docs/results/twenty-third-session/protocol.md,
# addendum 5; not shipped unless they pass the shipping rule): configs/ember-cpu-solve-mixed.yaml
# (three quarters of the starts part way through the scripted grasp, a share drawn between 0 and
# 95 % of its steps; a quarter at home) with the paper's clutter reset of up to four items:
#   ember-tamp examples --skill grasp-from-left-drawer --skills docs/results/twenty-third-session/grasp-from-left-drawer.yaml --count 100
#   ember-tamp train --skill grasp-from-left-drawer --skills docs/results/twenty-third-session/grasp-from-left-drawer.yaml \
#       --config configs/ember-cpu-solve-grasp.yaml --run runs/s24/G-left --pretrained-from weights/ember.safetensors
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
reset_start: 0.75
reset_solve: 0.95
head_data: skill
grasp_items: 4
