"""Grounding: learned success classifiers bound to the predicates of the PDDL domain.

- :mod:`.registry` the bindings (``domain/grounding.yaml`` and entry points), read without torch.
- :mod:`.grounder` a checkpoint's classifiers applied to an observation: every bound atom's
  probability, from one encoding and one batched pass.
- :mod:`.belief` instance-level belief kept by bookkeeping and revised by what the classifiers see.
"""
