# CE (the forty-eighth session): C2's recipe (the tasks' chains run by the executive itself,
# preludes included, calibrated on the run's own validation frames as the shipped CF), with each
# skill's last frame recorded in the chains (`chain_ends`), the frame `ground_at: both` reads
# the cabinet's contents and the holder from.
chains: 40
val_chains: 4
calibration: frames
chain_ends: true
