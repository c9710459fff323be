# The twenty-third session's arms O3 and O4 (docs/results/twenty-third-session/protocol.md,
# addendum 4; not shipped unless they pass the shipping rule): configs/ember-cpu-solve.yaml without
# its schedule. O1's first 60 trajectories, every start part way through the scripted solution
# (a share drawn between 0 and 95 %), opened the door 9 times; once its schedule moved the starts
# back, its next 180 opened it once. So here that mixture holds for all 240 trajectories, for three
# quarters of the starts; the other quarter begins at home:
#   ember-tamp train --skill open-cabinet --skills docs/results/twenty-third-session/open-cabinet.yaml \
#       --config configs/ember-cpu-solve-mixed.yaml --run runs/s24/O3 --pretrained-from weights/ember.safetensors
# O4 is the same with draw: 1 (configs/ember-cpu-solve-mixed.yaml --set draw=1, --run runs/s24/O4).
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
max_trajectories: 240
reset_start: 0.75
reset_solve: 0.95
head_data: skill

# Its draws (`--set draw=N`: 1; until the forty-fifth session each was a copy of this
# file with `draw: N` added, ember-cpu-solve-mixed-drawN.yaml).
# Draw 1: the twenty-third session's arm O4 (and O6, on O4's run).
