# configs/ember-cpu-staged.yaml with ten times the updates per trajectory (J = 200 instead of 20):
# the configuration that retrained open-right-drawer in the shipped weights (docs/journal.md,
# "A thirteenth session"). On the shipped latent, its random-action episodes collected afresh:
#   ember-tamp examples --skill open-right-drawer --count 100 --staged 70 --wander 30
#   ember-tamp train --skill open-right-drawer --config configs/ember-cpu-j200.yaml --run runs/s14/or-j200 \
#       --pretrained-from weights/ember.safetensors       # 224 random-action episodes, then 120 trajectories
#   ember-tamp export --run weights/ember.safetensors --skills-from runs/s14/or-j200:open-right-drawer \
#       --out weights/ember.safetensors
#   ember-tamp calibrate --weights weights/ember.safetensors
# (the session ran the export to a scratch file and copied it over the shipped one once it was
# measured). About 30 s per trajectory here, 61 minutes for the 120: the updates, not the collection.
schedule: frozen-latent
pretrain_trajectories: 16
pretrain_updates: 1500
pretrain_batch: 16
hidden: 192
batch_size: 32
J: 200
q_actions: 8
mpc:
  fast: true
min_trajectories: 20
max_trajectories: 120
reset_start: 0.5
head_data: skill

# Its draws (`--set draw=N`: 1, 2; until the forty-fifth session each was a copy of this
# file with `draw: N` added, ember-cpu-j200-drawN.yaml).
# Draw 1: the thirty-ninth session's arm J1 (addendum 3), 2 its arm J2 (addendum 6): the recipe drawn again in
# the scene of that session, on the shipped weights' shared model
# (docs/results/thirty-ninth-session/protocol.md):
#   ember-tamp examples --skill open-right-drawer --count 100 --staged 70 --wander 30
#   ember-tamp train --skill open-right-drawer --config configs/ember-cpu-j200.yaml --set draw=1 --run runs/s41/J1 \
#       --pretrained-from weights/ember.safetensors \
#       --skills docs/results/thirty-ninth-session/open-right-drawer-advance.yaml
