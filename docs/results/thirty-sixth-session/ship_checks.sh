#!/usr/bin/env bash
# Addendum 7 of this session's protocol: the checks a shipping graft must pass, as the
# thirty-fourth session's ship_checks.sh ran them for close-left-drawer, for ROW's skill. Run
# from the repository root before anything in weights/ changes:
#   bash docs/results/thirty-sixth-session/ship_checks.sh GRAFT ROW [OUT]
# (here runs/s38/GR1.safetensors place-in-right-drawer, then runs/s38/GLD1.safetensors
# place-in-left-drawer runs/s38/ship-gld1). Its calibration goes beside the graft; the records to
# OUT (runs/s38/ship unless given).
set -euo pipefail
G=$1 row=$2 out=${3:-runs/s38/ship}
E="ember-tamp --threads 1"
mkdir -p "$out"
$E calibrate --weights "$G" --json > "$out/calibrate.json" 2> "$out/calibrate.err"
$E eval grounding --stages --objects test --trials 10 --seed 23 -w "$G" --json > "$out/audit-stages-graft.json" 2> "$out/audit-g.err" &
$E eval grounding --stages --objects test --trials 10 --seed 23 --json > "$out/audit-stages-shipped.json" 2> "$out/audit-s.err"
wait
$E eval skills --methods ember --rows "$row" --trials 20 --objects test -w "$G" \
    --log "$out/t1-ember.jsonl" --json > "$out/t1-ember.json" 2> "$out/t1.err" &
$E eval skills --methods ember-no-dynamics,bee,ember-skill-reward --rows "$row" --trials 10 --objects test -w "$G" \
    --log "$out/t1-comp.jsonl" --json > "$out/t1-comp.json" 2> "$out/t1c.err"
wait
