"""ember-tamp: EMBER (Wu, Nair, Fei-Fei, Finn, CoRL 2021) as a PDDL-centric task-and-skill planner.

The PDDL domain in ``domain/ember.pddl`` is the single source of truth: learned success
classifiers ground its predicates, learned skills execute its actions, and a STRIPS planner
sequences those skills (see docs/architecture.md).
"""

__version__ = "0.1.0"
