# The configuration that trained weights/ember.safetensors: the fourth training of docs/journal.md
# ("A fourth training"), the first training's configuration
# (configs/ember-cpu.yaml) with the heads learning on each skill's own trajectories, as the
# paper trains them, and, outside this file, 70 of the open and close skills' 100 final-stage
# examples staged where those skills' own trajectories go (the other 30 the oracle's and --wander's):
#   ember-tamp examples --skill NAME --count 100 --staged 70 --wander 30  # the three open and three close skills
#   ember-tamp examples --skill NAME --count 100                # the other eight, as shipped
#   ember-tamp train --all --config configs/ember-cpu-staged.yaml --run runs/ember-staged \
#       --pretrained-from runs/ember-noise                      # (or without it: its own pretraining)
# Skills were then trained again with this same file on that run's pretraining, one new run
# each (the first skill of a run decides its draws), and chosen on validation objects (20
# trials; replaced when more successes than the shipped skill, unless the classifier it brings
# grounds an atom worse by more than 0.05 F1 on validation states: docs/journal.md, "A seventh
# session" and "An eighth session"); the chosen skills' heads and f_T replace the fourth training's:
#   ember-tamp train --skill open-left-drawer --config configs/ember-cpu-staged.yaml --run runs/open-control \
#       --pretrained-from runs/ember-staged
#   for s in open-right-drawer open-left-drawer close-right-drawer; do   # runs/retrain-e
#   for s in place-in-cabinet place-in-left-drawer place-in-right-drawer; do   # runs/retrain-h
#       ember-tamp train --skill $s --config configs/ember-cpu-staged.yaml --run RUN --pretrained-from runs/ember-staged
#   done   # (--pretrained-from matters only for a run's first skill)
#   ember-tamp export --run runs/ember-staged --skills-from runs/open-control:open-left-drawer \
#       --skills-from runs/retrain-e:close-right-drawer --skills-from runs/retrain-h:place-in-left-drawer \
#       --out weights/ember.safetensors
#   ember-tamp calibrate --weights weights/ember.safetensors     # weights/ember.calibration.json
# open-right-drawer was later retrained with ten times the updates per trajectory and grafted
# into those weights: configs/ember-cpu-j200.yaml says how (docs/journal.md, "A thirteenth session").
# Since "A sixteenth session" three place skills' YAML set a persistent gripper (`mpc:
# gripper_keep`), which applies in training and at test: place-in-left-drawer 0.97 (its shipped
# networks were trained before it did; this file with today's skills/ trains it with the
# setting, and that run gave 11/20 on validation against the shipped networks' 16), and
# place-in-cabinet 0.97 and place-in-right-drawer 0.9, each retrained with its setting on the
# shipped pretraining and grafted:
#   ember-tamp examples --skill NAME --count 100
#   ember-tamp train --skill NAME --config configs/ember-cpu-staged.yaml --run runs/s17/NAME \
#       --pretrained-from weights/ember.safetensors
#   ember-tamp export --run weights/ember.safetensors --skills-from runs/s17/NAME:NAME --out W
# close-left-drawer was trained again with this file in the ramped scene (docs/journal.md, "A
# thirty-third session"; shipped in "A thirty-fourth session", chosen on validation):
#   ember-tamp examples --skill close-left-drawer --count 100 --staged 70 --wander 30
#   ember-tamp train --skill close-left-drawer --config configs/ember-cpu-staged.yaml --run runs/s35/CL0 \
#       --pretrained-from weights/ember.safetensors
#   ember-tamp export --run weights/ember.safetensors --skills-from runs/s35/CL0:close-left-drawer --out W
#   ember-tamp calibrate --weights W
# place-in-right-drawer was drawn again with the gripper memory (`grip_memory: true`) and replaced the
# sixteenth session's draw: configs/ember-cpu-grip.yaml --set draw=1 says how ("A thirty-sixth session").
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

# Its draws (`--set draw=N`: 1, 2, 3, 4; until the forty-fifth session each was a copy of this
# file with `draw: N` added, ember-cpu-staged-drawN.yaml).
# Draw 1: the twenty-second session's arms R2-draw1, the ladder's second draw and R3-draw1
# (docs/results/twenty-second-session/protocol.md); 2, R2-draw2; 3 and 4, R2-draw3 and R2-draw4
# (addendum 11), each on the same pretraining (is a validation score a draw?):
#   ember-tamp train --skill close-cabinet --config configs/ember-cpu-staged.yaml --set draw=1 \
#       --run runs/s23/reach-draw1 --pretrained-from runs/s23/reach
# (--skills runs/s23/skills-ladder, --run runs/s23/ladder-draw1; --skills runs/s23/skills-reach6, --run
# runs/s23/reach6-draw1). Later sessions' controls drew it again likewise (docs/journal.md names them).

# Its budget raised (`--set max_trajectories=240`; until the forty-fifth session two copies of this
# file, ember-cpu-staged-longer.yaml and ember-cpu-staged-240.yaml): "A longer close-right-drawer" of
# docs/journal.md, close-right-drawer resumed on a copy of the fourth training's run after its 14
# skills had stopped at 120 (stopped by hand at 213 trajectories), and the twenty-second session's
# resumed arms (docs/results/twenty-second-session/protocol.md, addendum 9):
#   cp -r runs/ember-staged runs/ember-fifth
#   ember-tamp train --skill close-right-drawer --config configs/ember-cpu-staged.yaml --set max_trajectories=240 \
#       --run runs/ember-fifth
#   cp -r runs/s23/RUN runs/s23/RUN-240 && ember-tamp train --skill close-cabinet --config configs/ember-cpu-staged.yaml \
#       --set max_trajectories=240 --run runs/s23/RUN-240
