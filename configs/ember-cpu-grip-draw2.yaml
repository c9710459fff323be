# The thirty-sixth session's recipe with the gripper memory (`grip_memory: true`: the Q-functions and
# value heads read z and the robot's gripper command last executed; f_T and the classifiers read z
# alone; ours), drawn again: draws 2 and 3 are the thirty-seventh session's measure 6
# (docs/results/thirty-seventh-session/protocol.md, addendum 9).
#   ember-tamp train --skill SKILL --config THIS --run runs/s39/ARM --pretrained-from weights/ember.safetensors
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
grip_memory: true
draw: 2
