# The shipped configuration (configs/ember-cpu-staged.yaml) with the paper's training reset for the grasps:
# a clutter of up to six training objects at the site (docs/results.md, "A ninth session").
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
grasp_items: 6
