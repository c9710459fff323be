# The twenty-third session's insert-marker arms (docs/results/twenty-third-session/protocol.md; not
# shipped unless they pass the shipping rule): the shipped recipe (configs/ember-cpu-staged.yaml)
# with a reverse curriculum of training starts. Opened right over the holder, the upright marker
# drops into it (10 of 10 probes with the hand over its centre, 7 of 10 within 1 cm), but the
# shipped reset leaves the hand up to 4 cm off, where an opened hand misses: the first training's
# insert-marker saw one insertion in 120 trajectories. So the first starts leave the marker over
# the holder (±0.5 cm), and later ones further off, then half of them at home, as shipped:
#   ember-tamp examples --skill insert-marker --count 100
#   ember-tamp train --skill insert-marker --config configs/ember-cpu-insert.yaml --run runs/s24/I1 \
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
max_trajectories: 240
reset_start: 1.0
reset_jitter_cm: 0.5
head_data: skill
reset_schedule:
- {after: 60, start: 1.0, jitter_cm: 1.5, height_cm: 8.0}
- {after: 120, start: 0.75, jitter_cm: 3.0, height_cm: 8.0}
- {after: 180, start: 0.5, jitter_cm: 4.0, height_cm: 8.0}
