# The third training of 2026-12-14 (docs/journal.md, "A third training"): configs/ember-cpu.yaml
# with two changes aimed at the success classifiers, both from the diagnosis of that section:
# - examples photographed where the robot goes: `ember-tamp examples --skill NAME --count 100
#   --wander 30 --scatter 50` (`--scatter 100` for the three close skills), so that half of each
#   final stage's examples (all, for the closes) come from random-action states of any skill's
#   start in which the success holds (docs/sim.md);
# - for the three open stages, Eq. 3 reads the robot's data D as unlabelled rather than
#   negative (nnPU, docs/learning.md), with a prior of roughly the share of D in which the
#   drawer or door is open: 3 of the 14 skills start with a given drawer open (about 0.2), 2
#   with the cabinet open (about 0.15). Checked on held-out episodes of an earlier run's D
#   (train objects; `python docs/results/pu_experiment.py`); the close and place stages were
#   worse with a prior there and keep the paper's Eq. 3.
# Run (the per-skill phase only, from the second training's pretraining):
#   ember-tamp train --all --config configs/ember-cpu-pu.yaml --run runs/ember-pu --pretrained-from runs/ember-noise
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
classifier_priors:
  open-cabinet/opened: 0.15
  open-left-drawer/opened: 0.2
  open-right-drawer/opened: 0.2
