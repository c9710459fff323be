# The twenty-sixth session's arms (docs/journal.md, "A twenty-sixth session"): the shipped recipe,
# configs/ember-cpu-staged.yaml, with one change: the maximum over actions in Eq. 4's targets and
# in the value head's targets is taken over 64 uniformly drawn actions instead of 8.
#   ember-tamp train --skill NAME --config configs/ember-cpu-qa64.yaml --run runs/s27/NAME \
#       --pretrained-from weights/ember.safetensors
schedule: frozen-latent
pretrain_trajectories: 16
pretrain_updates: 1500
pretrain_batch: 16
hidden: 192
batch_size: 32
J: 20
q_actions: 64
mpc:
  fast: true
min_trajectories: 20
max_trajectories: 120
reset_start: 0.5
head_data: skill
