# The twenty-first session's close-cabinet arm "path" (docs/results/twenty-first-session/protocol.md;
# not shipped unless it passes the shipping rule): configs/ember-cpu-staged.yaml to the issue's budget
# of 300 trajectories, with a reverse curriculum along the reset's approach (reset_path): every start
# at the site for 60 trajectories, then starts stopped ever earlier on the way there from home, then
# half of them at home:
#   ember-tamp train --skill close-cabinet --config configs/ember-cpu-path.yaml \
#       --run runs/s22/close-path --pretrained-from runs/s22/close-cabinet
# and the same for place-in-cabinet, arm "place-path" (--run runs/s22/place-path).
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
max_trajectories: 300
reset_start: 1.0
head_data: skill
reset_schedule:
- {after: 60, start: 1.0, jitter_cm: 4.0, height_cm: 8.0, path: 0.6}
- {after: 120, start: 1.0, jitter_cm: 4.0, height_cm: 8.0, path: 0.3}
- {after: 180, start: 0.8, jitter_cm: 4.0, height_cm: 8.0, path: 0.0}
- {after: 240, start: 0.5, jitter_cm: 4.0, height_cm: 8.0, path: 0.0}
