# The grounding registry: which learned classifier tells whether an atom of domain/ember.pddl
# holds, from what the cameras see.
#
# The classifiers see locations, not identities: `?` stands for "some item" (or marker), so
# `(at ? desk)` reads "an item rests on the desk". Which item is where comes from the problem's
# :init and the planned effects of each skill (docs/grounding.md says how a disagreement revises
# that belief).
#
# `stages` names stage classifiers of the shared model (`<skill>/<stage>` of skills/*.yaml): a
# skill's post-condition classifier binds the atoms its action adds. With several stages, the
# atom holds if any of them fires (the three grasp skills all see "something is held").
# Negated preconditions, like (not (opened left-drawer)), are derived by negation and need no
# entry. A third-party binding may name `entry_point: "package.module:function"` instead.
#
# `home: false`: the cameras cannot read the atom with the arm at home (an item in the cabinet
# covers 0-5 pixels of one camera from there; docs/results/cabinet_pixels.py). A reading that it
# does not hold then counts only on the last frame of a skill that was to change it, and the
# belief keeps the atom everywhere else (docs/execution.md, "where the state is read").

bindings:
  - atom: (opened left-drawer)
    stages: [open-left-drawer/opened]
    head: true
  - atom: (opened right-drawer)
    stages: [open-right-drawer/opened]
    head: true
  - atom: (opened cabinet)
    stages: [open-cabinet/opened]
    head: true
  - atom: (grasped robot)
    stages: [grasp-from-desk/grasped, grasp-from-left-drawer/grasped, grasp-from-right-drawer/grasped]
    head: true
  - atom: (in ? robot)
    stages: [grasp-from-desk/grasped, grasp-from-left-drawer/grasped, grasp-from-right-drawer/grasped]
    head: true
  - atom: (at ? desk)
    stages: [place-on-desk/placed]
    head: true
  - atom: (at ? cabinet)
    stages: [place-in-cabinet/placed]
    head: true
    home: false
  - atom: (at ? left-drawer)
    stages: [place-in-left-drawer/placed]
    head: true
  - atom: (at ? right-drawer)
    stages: [place-in-right-drawer/placed]
    head: true
  - atom: (inserted ?)
    stages: [insert-marker/inserted]
    head: true
    home: false
