# The second training of 2026-12-14 (docs/journal.md, "A second training"): configs/ember-cpu.yaml
# plus two changes against Eq. 3 memorising its 100 examples (docs/learning.md):
# skill_negatives, half of each stage's negatives from its own skill's trajectories, and
# classifier_noise, Gaussian noise on both sides' latents while the classifiers train. Its
# examples were rendered with `ember-tamp examples --skill NAME --count 100 --wander 30`.
# Measured: classifier recall and grounding F1 (eight of ten atoms) up, precision down, Table 1 down (3/340 against
# the shipped weights' 25/340), so its weights were not shipped.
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
skill_negatives: 0.5
classifier_noise: 1.5
