#!/usr/bin/env bash
# Addendum 1 of this session's protocol: a skill's run from an earlier session trained on to 180,
# 240 and 300 trajectories, exported at each budget and grafted in fp16 into the shipped weights.
# Run from the repository root:
#   bash docs/results/thirty-fourth-session/budget.sh SKILL SRC ARM
# e.g. open-left-drawer runs/s34 OLN0. An arm whose name ends in 1 is the recipe's draw 1
# (configs/ember-cpu-staged.yaml --set draw=1), any other draw 0. Each budget is the same
# configuration with `--set max_trajectories=N` (the stopping rule, which may change on resume).
set -euo pipefail
skill=$1 src=$2 arm=$3
draw=0
[ "${arm: -1}" = 1 ] && draw=1
out=runs/s36
[ -d "$out/$arm" ] || cp -r "$src/$arm" "$out/$arm"
[ -f "$out/$arm-120.safetensors" ] || cp "$src/$arm.safetensors" "$out/$arm-120.safetensors"
for n in 180 240 300; do
    ember-tamp --threads 1 train --skill "$skill" --config configs/ember-cpu-staged.yaml \
        --set draw=$draw,max_trajectories=$n --run "$out/$arm" > "$out/train-$arm-$n.log" 2>&1
    ember-tamp export --run weights/ember.safetensors --skills-from "$out/$arm:$skill" \
        --out "$out/$arm-$n.safetensors" >> "$out/train-$arm-$n.log" 2>&1
done
