#!/usr/bin/env bash
# Addendum 1: shipped release skills on validation seed SEED (20 trials) with and without
# --mpc gripper_latch=true, two processes at a time. Run from the repository root:
#   bash docs/results/fifty-second-session/latch_test_time.sh SEED ROW...
set -euo pipefail
seed=$1
shift
val() {  # ROW NAME [--mpc ...]
    local out=runs/s57/tt-$2-$1-s$seed
    [ -f "$out.json" ] && return
    ember-tamp --threads 1 eval skills --methods ember --rows "$1" --trials 20 --objects val --seed "$seed" \
        "${@:3}" --log "$out.jsonl" --json > "$out.tmp" 2> "$out.err"
    mv "$out.tmp" "$out.json"
}
for row in "$@"; do
    for j in "$row shipped" "$row latch --mpc gripper_latch=true"; do
        while [ "$(jobs -rp | wc -l)" -ge 2 ]; do sleep 5; done
        val $j &
    done
done
wait
