# CM (the forty-ninth session): CS's recipe (C2's chains, each skill's last frame, the chains'
# skills run to their scripts' ends), half of the chains' insertions aimed 3-6 cm beside the
# holder (`chain_miss`), so the heads see markers let go beside the cup or on its rim.
chains: 40
val_chains: 4
calibration: frames
chain_ends: true
chain_stop: script
chain_miss: 0.5
