#!/usr/bin/env bash
# This session's validation trials: the thirty-fourth session's val.sh on this session's runs.
# ROW on validation objects, 20 trials per seed, for each named arm: ARM
# (runs/s38/ARM.safetensors), `shipped` (weights/ember.safetensors), or NAME=PATH for weights
# elsewhere. Run from the repository root:
#   bash docs/results/thirty-sixth-session/val.sh ROW "SEEDS" ARM...
# Each (arm, seed) writes runs/s38/val-NAME-ROW-sSEED.json and its trials' log (.jsonl).
VAL_RUNS=runs/s38 exec bash "$(dirname "$0")/../thirty-fourth-session/val.sh" "$@"
