#!/usr/bin/env bash
# This session's validation trials: the thirty-fourth session's val.sh on this session's runs.
# ROW on validation objects, 20 trials per seed, for each named arm: ARM
# (runs/s37/ARM.safetensors), `shipped` (weights/ember.safetensors), or NAME=PATH for weights
# elsewhere (an earlier session's draw). Run from the repository root:
#   bash docs/results/thirty-fifth-session/val.sh ROW "SEEDS" ARM...
# Each (arm, seed) writes runs/s37/val-NAME-ROW-sSEED.json and its trials' log (.jsonl).
VAL_RUNS=runs/s37 exec bash "$(dirname "$0")/../thirty-fourth-session/val.sh" "$@"
