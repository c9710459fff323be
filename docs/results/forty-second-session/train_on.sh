#!/usr/bin/env bash
# Addendum 3 of this session's protocol: a close-cabinet arm (runs/s44/ARM, 120 trajectories) trained
# on to 300 in a copy (runs/s44/ARM-300), CONFIG's budget raised (`--set max_trajectories=300`) and
# nothing else changed, then exported and grafted in fp16 into the shipped weights. Run from the
# repository root:
#   bash docs/results/forty-second-session/train_on.sh ARM CONFIG [DRAW]
# (CT0 configs/ember-cpu-staged.yaml, CT1 the same and 1, CS0 -staged-solve.yaml, CS1 the same
# and 1; the skill file is this folder's close-cabinet-tipped.yaml).
set -euo pipefail
arm=$1 cfg=$2 draw=${3:+draw=$3,}
out=runs/s44
[ -d "$out/$arm-300" ] || cp -r "$out/$arm" "$out/$arm-300"
ember-tamp --threads 1 train --skill close-cabinet --config "$cfg" --set ${draw}max_trajectories=300 --run "$out/$arm-300" \
    --skills docs/results/forty-second-session/close-cabinet-tipped.yaml > "$out/train-$arm-300.log" 2>&1
ember-tamp export --run weights/ember.safetensors --skills-from "$out/$arm-300:close-cabinet" \
    --out "$out/$arm-300.safetensors" >> "$out/train-$arm-300.log" 2>&1
