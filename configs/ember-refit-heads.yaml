# The refit's control (docs/journal.md, "A sixth session", 4): the heads and f_T refitted on the shipped
# run's D on the shipped latent (no VAE updates, the shipped beta), the three close skills only:
#   ember-tamp train --skill close-left-drawer --config configs/ember-refit-heads.yaml --run runs/ember-heads --dataset runs/ember-staged
#   (then close-right-drawer and close-cabinet, the same way)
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
beta: 1.0
recon_foreground: 0.0
dataset_vae_updates: 0
dataset_vae_batch: 64
dataset_updates: 2400
