# configs/ember-cpu-labels5.yaml (a person answers five queries per trajectory, `label_queries: 5`,
# the twenty-fourth session's lever) with Eq. 4's targets backed up over five of a window's steps
# (`n_step: 5`): the thirty-fifth session's arm LN0 (docs/journal.md, "A thirty-fifth session").
#   bash docs/results/thirty-fifth-session/train.sh place-in-cabinet LN0 configs/ember-cpu-labels5-nstep.yaml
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
n_step: 5

# Its draws (`--set draw=N`: 1; until the forty-fifth session each was a copy of this
# file with `draw: N` added, ember-cpu-labels5-nstep-drawN.yaml).
# Draw 1: the thirty-fifth session's arm LN1 (docs/journal.md, "A thirty-fifth session"):
#   bash docs/results/thirty-fifth-session/train.sh place-in-cabinet LN1 configs/ember-cpu-labels5-nstep.yaml 1
