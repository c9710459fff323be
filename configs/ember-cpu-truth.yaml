# The twenty-sixth session's diagnostic (docs/journal.md, "A twenty-sixth session"): the shipped recipe,
# configs/ember-cpu-staged.yaml, with a perfect success classifier in the learner's place: Eq. 4's
# reward, and the stage the collecting policy is in, are the simulator's check of each stage's
# conditions (`reward: truth`, privileged; never shipped). It asks what the classifiers cost.
#   ember-tamp train --skill NAME --config configs/ember-cpu-truth.yaml --run runs/s27/T-NAME \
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

# Its draws (`--set draw=N`: 1, 2; until the forty-fifth session each was a copy of this
# file with `draw: N` added, ember-cpu-truth-drawN.yaml).
# Draw 1: the thirty-fifth session's arm TP1-1, draw 2 its TP1-2 (docs/journal.md, "A thirty-fifth session"):
#   bash docs/results/thirty-fifth-session/train.sh place-in-cabinet TP1-1 configs/ember-cpu-truth.yaml 1
