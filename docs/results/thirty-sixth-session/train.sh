#!/usr/bin/env bash
# This session's arms: SKILL trained with CONFIG on the shipped weights' shared model (120
# trajectories), exported and grafted in fp16 into the shipped weights as runs/s38/ARM.safetensors.
# Run from the repository root:
#   bash docs/results/thirty-sixth-session/train.sh SKILL ARM CONFIG [SKILL_FILE]
# (addendum 1: GP0 configs/ember-cpu-grip.yaml, GP1 the same with TRAIN_DRAW=1, TG0
# -truth-grip.yaml, TG1 the same with TRAIN_DRAW=1). TRAIN_DRAW is the configuration's draw
# (`--set draw=N`; the file's own unless given). TRAIN_RUNS names another folder for the runs
# (the thirty-seventh session's runs/s39).
set -euo pipefail
skill=$1 arm=$2 cfg=$3 file=${4:-}  # SKILL_FILE: the skill's YAML in place of skills/'s (--skills)
out=${TRAIN_RUNS:-runs/s38}
mkdir -p "$out"
ember-tamp --threads 1 train --skill "$skill" --config "$cfg" ${TRAIN_DRAW:+--set draw=$TRAIN_DRAW} --run "$out/$arm" \
    --pretrained-from weights/ember.safetensors ${file:+--skills "$file"} > "$out/train-$arm.log" 2>&1
ember-tamp export --run weights/ember.safetensors --skills-from "$out/$arm:$skill" \
    --out "$out/$arm.safetensors" >> "$out/train-$arm.log" 2>&1
