#!/usr/bin/env bash
# This session's validation trials: ROW on validation objects, 20 trials per seed, for each
# named arm: ARM (runs/s37/ARM.safetensors), `shipped` (weights/ember.safetensors), or
# NAME=PATH for weights elsewhere (an earlier session's draw). Run from the repository root:
#   bash docs/results/thirty-fifth-session/val.sh ROW "SEEDS" ARM...
# Each (arm, seed) writes runs/s37/val-NAME-ROW-sSEED.json and its trials' log (.jsonl).
set -euo pipefail
row=$1 seeds=$2
shift 2
for arm in "$@"; do
    name=${arm%%=*} w=runs/s37/$arm.safetensors
    [ "$arm" = shipped ] && w=weights/ember.safetensors
    [ "$name" != "$arm" ] && w=${arm#*=}
    for s in $seeds; do
        out=runs/s37/val-$name-$row-s$s
        [ -f "$out.json" ] && continue
        ember-tamp --threads 1 eval skills --methods ember --rows "$row" --trials 20 --objects val --seed "$s" \
            -w "$w" --log "$out.jsonl" --json > "$out.tmp" 2> "$out.err"
        mv "$out.tmp" "$out.json"
    done
done
