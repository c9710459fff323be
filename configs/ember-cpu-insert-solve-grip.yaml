# The fifty-first session's insert-marker arms IS0, IS1 (docs/results/fifty-first-session/protocol.md,
# addendum 4; not shipped unless they pass its rule): the insert curriculum with the gripper memory
# (configs/ember-cpu-insert-grip.yaml), each start first run part way through the scripted
# insertion (reset_solve: the marker carried over the cup and down towards it; none of the
# script's actions enter D), for a uniformly drawn share of its steps up to 95 %, later up to 70 %
# and 40 %, then none. That session found the release rewarded almost only from starts within 1.5
# cm of the cup's centre, and not learned from further off:
#   ember-tamp examples --skill insert-marker --skills docs/results/forty-first-session/insert-marker.yaml --count 100 --wander 30
#   ember-tamp train --skill insert-marker --config configs/ember-cpu-insert-solve-grip.yaml --run RUN \
#       --skills docs/results/forty-first-session/insert-marker.yaml --pretrained-from weights/ember.safetensors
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
reset_solve: 0.95
head_data: skill
grip_memory: true
reset_schedule:
- {after: 60, start: 1.0, jitter_cm: 1.5, height_cm: 8.0, solve: 0.7}
- {after: 120, start: 0.75, jitter_cm: 3.0, height_cm: 8.0, solve: 0.4}
- {after: 180, start: 0.5, jitter_cm: 4.0, height_cm: 8.0}
