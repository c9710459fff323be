# The shipped configuration (configs/ember-cpu-staged.yaml) with the paper's training reset for the grasps:
# a clutter of up to six training objects at the site (docs/journal.md, "A ninth session").
# Not shipped. The arms of that section, each a new run on the shipped run's pretraining, e.g. (G):
#   ember-tamp examples --skill grasp-from-left-drawer --count 400 --staged 400 --seed 2 --out A   # A/grasped
#   ember-tamp examples --skill grasp-from-left-drawer --count 100 --staged 70 --wander 30 --out B  # B/around-object
#   (DIR holding A/grasped and B/around-object; `examples: DIR` in a copy of the skill's YAML, in SKILLS_COPY)
#   ember-tamp train --skill grasp-from-left-drawer --config configs/ember-cpu-grasp.yaml --run runs/grasp-g \
#       --skills SKILLS_COPY --pretrained-from runs/ember-staged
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
grasp_items: 6
