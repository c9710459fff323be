# The first training of docs/journal.md (shipped until the fourth; configs/ember-cpu-staged.yaml trained the shipped weights).
# Paper values kept: H = 50 / 100, m0 = 150, m1 = 200, L = 5, gamma = 0.98, four cameras,
# five-layer heads. Ours, for the CPU budget: the frozen-latent schedule, the fast MPC mode
# while collecting, narrower heads (192), and a trajectory budget well under the paper's.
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
