# C2 (protocol addendum 2): C's recipe, the chains recorded by the executive itself (the skills'
# scripted preludes run), calibrated on the run's own validation frames as CF.
chains: 40
val_chains: 4
calibration: frames
