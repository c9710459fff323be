# The eighteenth session's pilot (docs/journal.md, "An eighteenth session"; not shipped): the
# shipped configuration (configs/ember-cpu-staged.yaml) with the colour cue appended to the
# latent (`cue: rare-colour`, models.ColourCue): where each camera's rarely seen colours are
# among its moving pixels, which Eq. 1's latent does not keep. On the shipped weights' f_enc and
# f_dec, the cue fitted on the run's own random-action data, f_T fitted afresh on cached latents:
#   ember-tamp train --skill grasp-from-desk --config configs/ember-cpu-cue.yaml --run runs/s19/grasp-from-desk-cue \
#       --pretrained-from weights/ember.safetensors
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
