#!/usr/bin/env bash
# Addendum 5 of this session's protocol: close-left-drawer trained with `reward_holdout` on the
# pretraining of last session's CL0 (or CL1), exported at 120, 180, 240 and 300 trajectories and
# grafted in fp16 into the shipped weights. Run from the repository root:
#   bash docs/results/thirty-fourth-session/holdout.sh ARM
# (ARM: HO0, on runs/s35/CL0's pretraining with configs/ember-cpu-holdout.yaml; HO1, on CL1's
# with `--set draw=1`.) Each budget is `--set max_trajectories=N` (the stopping rule).
set -euo pipefail
arm=$1
case $arm in
    HO0) draw=0 src=runs/s35/CL0 ;;
    HO1) draw=1 src=runs/s35/CL1 ;;
    *) echo "ARM is HO0 or HO1" >&2; exit 2 ;;
esac
out=runs/s36
from=(--pretrained-from "$src")
[ -d "$out/$arm" ] && from=()
for n in 120 180 240 300; do
    ember-tamp --threads 1 train --skill close-left-drawer --config configs/ember-cpu-holdout.yaml \
        --set draw=$draw,max_trajectories=$n --run "$out/$arm" "${from[@]}" \
        > "$out/train-$arm-$n.log" 2>&1
    from=()
    ember-tamp export --run weights/ember.safetensors --skills-from "$out/$arm:close-left-drawer" \
        --out "$out/$arm-$n.safetensors" >> "$out/train-$arm-$n.log" 2>&1
done
