# The eighteenth session's third arm (docs/journal.md, "An eighteenth session"; not shipped):
# configs/ember-cpu-cue.yaml with the grasp's two stages reading D as unlabelled (nnPU,
# `classifier_priors`, about the share of the cue run's frames with an item held), on that
# run's pretraining:
#   ember-tamp train --skill grasp-from-desk --config configs/ember-cpu-cue-pu.yaml \
#       --run runs/s19/grasp-from-desk-cue-pu --pretrained-from runs/s19/grasp-from-desk-cue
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
cue: rare-colour
classifier_priors:
  grasp-from-desk/around-object: 0.02
  grasp-from-desk/grasped: 0.02
