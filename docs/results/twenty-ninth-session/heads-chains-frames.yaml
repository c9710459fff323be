# C's recipe (heads-chains.yaml), its Platt scaling fitted on the run's own validation frames
# (protocol addendum 1): train-grounding on C's run refits nothing.
chains: 40
val_chains: 4
calibration: frames
