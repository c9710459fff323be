# EMBER refitted on the dataset D that the shipped weights' run collected (docs/journal.md,
# "A sixth session"; docs/learning.md, "Refitting EMBER on its own D"): the shipped
# configuration (configs/ember-cpu-staged.yaml), then, collecting nothing,
#   1. the VAE refitted on frames of all of D (2 400 updates of 64 frames, from the run's VAE),
#      with the KL weight at 0.1 and moving pixels' error weighted 1 + 10;
#   2. per skill, fresh heads and f_T, 2 400 updates of Algorithm 1's per-skill step on latents
#      (what the online phase gave each skill: 20 updates after each of 120 trajectories).
#   ember-tamp train --all --config configs/ember-refit.yaml --run runs/ember-refit --dataset runs/ember-staged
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
beta: 0.1
recon_foreground: 10.0
dataset_vae_updates: 2400
dataset_vae_batch: 64
dataset_updates: 2400
