# CS (the forty-eighth session, addendum 4): CE's recipe (C2's chains with each skill's last
# frame), the chains' skills run to their scripts' ends (`chain_stop: script`), as the oracle's
# skills end under a learned grounding, not stopped when the truth sees their effects.
chains: 40
val_chains: 4
calibration: frames
chain_ends: true
chain_stop: script
