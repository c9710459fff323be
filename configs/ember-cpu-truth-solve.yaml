# The twenty-sixth session's second diagnostic arm, T-PC-S: configs/ember-cpu-truth.yaml with the
# starts at the site (half of them, as shipped) run part of the way through the scripted solution
# (reset_solve: up to 0.9 of it), so that the last stage meets its reward more often.
# The first diagnostic (docs/journal.md, "A twenty-sixth session"): the shipped recipe,
# configs/ember-cpu-staged.yaml, with a perfect success classifier in the learner's place: Eq. 4's
# reward, and the stage the collecting policy is in, are the simulator's check of each stage's
# conditions (`reward: truth`, privileged; never shipped). It asks what the classifiers cost.
#   ember-tamp train --skill NAME --config configs/ember-cpu-truth-solve.yaml --run runs/s27/T-NAME-S \
#       --pretrained-from weights/ember.safetensors
#   python docs/results/stop_rules.py record GRAFT OUT.jsonl val 20 ROW 0 - told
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
reward: truth
reset_solve: 0.9
