#!/usr/bin/env bash
# This session's arms (protocol.md, measure 1): SKILL trained with n_step: 5 on the shipped
# weights' shared model, 120 trajectories, exported and grafted in fp16 into the shipped weights.
# Run from the repository root:
#   bash docs/results/thirty-fifth-session/train.sh SKILL ARM
# An arm whose name ends in 1 is draw 1 (`--set draw=1`), any other draw 0;
# a third argument names another configuration, drawn as a fourth says (addendum 1's arms:
#   bash docs/results/thirty-fifth-session/train.sh place-in-cabinet TP1 configs/ember-cpu-truth.yaml
#   bash docs/results/thirty-fifth-session/train.sh place-in-cabinet TP5 configs/ember-cpu-truth-nstep.yaml).
set -euo pipefail
skill=$1 arm=$2
cfg=${3:-configs/ember-cpu-nstep.yaml} draw=${4:-}
[ -z "${3:-}" ] && [ "${arm: -1}" = 1 ] && draw=1
out=runs/s37
mkdir -p "$out"
ember-tamp --threads 1 train --skill "$skill" --config "$cfg" ${draw:+--set draw=$draw} --run "$out/$arm" \
    --pretrained-from weights/ember.safetensors > "$out/train-$arm.log" 2>&1
ember-tamp export --run weights/ember.safetensors --skills-from "$out/$arm:$skill" \
    --out "$out/$arm.safetensors" >> "$out/train-$arm.log" 2>&1
