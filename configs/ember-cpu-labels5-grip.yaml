# The thirty-sixth session's arms (docs/results/thirty-sixth-session/protocol.md, addendum 3): a
# person's labels on five frames of each trajectory (`label_queries: 5`, configs/ember-cpu-labels5.yaml)
# with the gripper memory (`grip_memory: true`: the Q-functions and value heads read z and the robot's
# gripper command last executed; f_T and the classifiers read z alone; ours).
#   ember-tamp train --skill place-in-cabinet --config THIS --run runs/s38/ARM --pretrained-from weights/ember.safetensors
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
label_queries: 5
grip_memory: true

# Its draws (`--set draw=N`: 1; until the forty-fifth session each was a copy of this
# file with `draw: N` added, ember-cpu-labels5-grip-drawN.yaml).
# Draw 1: the thirty-sixth session's arm GL1 (addendum 3).
