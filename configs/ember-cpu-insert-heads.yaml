# The forty-first session's arms IH0 (IH1: `--set draw=1`): configs/ember-cpu-insert-grip.yaml with the last stage's
# reward read by the grounding heads (`reward: grounding`; ours; docs/learning.md).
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
grip_memory: true
reset_schedule:
- {after: 60, start: 1.0, jitter_cm: 1.5, height_cm: 8.0}
- {after: 120, start: 0.75, jitter_cm: 3.0, height_cm: 8.0}
- {after: 180, start: 0.5, jitter_cm: 4.0, height_cm: 8.0}
reward: grounding

# Its draws (`--set draw=N`: 1; until the forty-fifth session each was a copy of this
# file with `draw: N` added, ember-cpu-insert-heads-drawN.yaml).
# Draw 1: the forty-first session's arm IH1.
