#!/usr/bin/env bash
# This session's validation trials: ROW on validation objects, 20 trials per seed, for each
# named arm: ARM (runs/s36/ARM.safetensors), `shipped` (weights/ember.safetensors), or
# NAME=PATH for weights elsewhere. Run from the repository root:
#   bash docs/results/thirty-fourth-session/val.sh ROW "SEEDS" ARM...
# Each (arm, seed) writes runs/s36/val-NAME-ROW-sSEED.json and its trials' log (.jsonl); a
# grasp's row (grasp-from-desk/single) is named with a dash there (grasp-from-desk-single).
# VAL_RUNS names another folder for the arms and the records (the thirty-fifth session's runs/s37);
# VAL_METHOD another method than ember, VAL_ARGS more options for `eval skills` (the thirty-eighth
# session's `--mpc stage_rule=recheck`), each named in the arm's records by VAL_TAG.
set -euo pipefail
row=$1 seeds=$2
runs=${VAL_RUNS:-runs/s36}
shift 2
for arm in "$@"; do
    name=${arm%%=*} w=$runs/$arm.safetensors
    [ "$arm" = shipped ] && w=weights/ember.safetensors
    [ "$name" != "$arm" ] && w=${arm#*=}
    for s in $seeds; do
        out=$runs/val-$name${VAL_TAG:-}-${row//\//-}-s$s  # a grasp's row/kind as row-kind
        [ -f "$out.json" ] && continue
        ember-tamp --threads 1 eval skills --methods "${VAL_METHOD:-ember}" ${VAL_ARGS:-} --rows "$row" --trials 20 --objects val --seed "$s" \
            -w "$w" --log "$out.jsonl" --json > "$out.tmp" 2> "$out.err"
        mv "$out.tmp" "$out.json"
    done
done
