# The twenty-first session's close-cabinet arm "q2-path" (docs/results/twenty-first-session/protocol.md;
# not shipped unless it passes the shipping rule): Q2's run (configs/ember-cpu-staged.yaml, 120
# trajectories, half of them from the site) resumed on a copy to 300, its starts from the 120th on
# moved back along the reset's approach (reset_path) towards home:
#   cp -r runs/s22/close-cabinet runs/s22/q2-path
#   ember-tamp train --skill close-cabinet --config configs/ember-cpu-path-resume.yaml --run runs/s22/q2-path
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
reset_start: 0.5
head_data: skill
reset_schedule:
- {after: 120, start: 1.0, jitter_cm: 4.0, height_cm: 8.0, path: 0.5}
- {after: 180, start: 0.8, jitter_cm: 4.0, height_cm: 8.0, path: 0.0}
- {after: 240, start: 0.5, jitter_cm: 4.0, height_cm: 8.0, path: 0.0}
