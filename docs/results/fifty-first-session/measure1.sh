#!/usr/bin/env bash
# The fifty-first session's measures (protocol.md): export each arm grafted into the shipped
# weights, then validation seed SEED (20 trials) for each arm under the low-stage skill file (or
# the skill file SKILLS names: addendum 2's arms, the forty-first session's) and, unless
# WITH_SHIPPED=0, for the shipped skill under skills/, two processes at a time. Run from the
# repository root:
#   bash docs/results/fifty-first-session/measure1.sh SEED ARM...
#   SKILLS=docs/results/forty-first-session/insert-marker.yaml WITH_SHIPPED=0 bash docs/results/fifty-first-session/measure1.sh 0 IW0 IW1
set -euo pipefail
seed=$1
shift
low=${SKILLS:-docs/results/fifty-first-session/insert-marker-low.yaml}
for arm in "$@"; do
    [ -f runs/s56/$arm.safetensors ] || ember-tamp export --run weights/ember.safetensors \
        --skills-from runs/s56/$arm:insert-marker --out runs/s56/$arm.safetensors
done
val() {  # NAME WEIGHTS [--skills FILE]
    local out=runs/s56/val-$1-insert-marker-s$seed
    [ -f "$out.json" ] && return
    ember-tamp --threads 1 eval skills --methods ember --rows insert-marker --trials 20 --objects val \
        --seed "$seed" -w "$2" "${@:3}" --log "$out.jsonl" --json > "$out.tmp" 2> "$out.err"
    mv "$out.tmp" "$out.json"
}
jobs=()
for arm in "$@"; do jobs+=("$arm runs/s56/$arm.safetensors --skills $low"); done
[ "${WITH_SHIPPED:-1}" = 1 ] && jobs+=("shipped weights/ember.safetensors")
for j in "${jobs[@]}"; do
    while [ "$(jobs -rp | wc -l)" -ge 2 ]; do sleep 5; done
    val $j &
done
wait
