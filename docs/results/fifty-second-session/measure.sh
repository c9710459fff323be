#!/usr/bin/env bash
# The fifty-second session's measures (protocol.md), for each ARM trained in runs/s57: export it
# grafted into the shipped weights (fp16), validation seed SEED (20 trials) under the latch's skill
# file, then the traces from 10 validation starts from home, two processes at a time. Run from the
# repository root:
#   [SKILLS=FILE] bash docs/results/fifty-second-session/measure.sh SEED ARM...
# (SKILLS: the skill file, the latch's by default; addendum 3's arms, insert-marker-release.yaml)
set -euo pipefail
seed=$1
shift
skills=${SKILLS:-docs/results/fifty-second-session/insert-marker-latch.yaml}
here=docs/results/fifty-second-session
for arm in "$@"; do
    [ -f runs/s57/$arm.safetensors ] || ember-tamp export --run weights/ember.safetensors \
        --skills-from runs/s57/$arm:insert-marker --out runs/s57/$arm.safetensors
done
val() {  # ARM
    local out=runs/s57/val-$1-insert-marker-s$seed
    [ -f "$out.json" ] && return
    ember-tamp --threads 1 eval skills --methods ember --rows insert-marker --trials 20 --objects val \
        --seed "$seed" -w runs/s57/$1.safetensors --skills $skills --log "$out.jsonl" --json > "$out.tmp" 2> "$out.err"
    mv "$out.tmp" "$out.json"
}
trace() {  # ARM
    local out=$here/trace-$1-home.txt
    [ -f "$out" ] && return
    python docs/results/door_trace.py runs/s57/$1.safetensors insert-marker 10 val home $skills > "$out.tmp" 2> /dev/null
    mv "$out.tmp" "$out"
}
jobs_=()
for arm in "$@"; do jobs_+=("val $arm"); done
[ "$seed" = 0 ] && for arm in "$@"; do jobs_+=("trace $arm"); done
for j in "${jobs_[@]}"; do
    while [ "$(jobs -rp | wc -l)" -ge 2 ]; do sleep 5; done
    $j &
done
wait
