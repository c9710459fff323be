#!/usr/bin/env bash
# Measure 4 of the thirtieth session's protocol: the oracle's skills on organize-desk, test objects,
# seeds 0-3, each perturbation, grounded by the CF heads with GROUND_AT (both or split) and the
# experiment's registry.
#   bash docs/results/thirtieth-session/perturbed.sh ARM GROUND_AT OUT_DIR
# Appends one JSON line per run to OUT_DIR/perturbed-ARM.jsonl; a run already there is skipped.
set -euo pipefail
arm=$1 where=$2 out=$3
heads=docs/results/twenty-ninth-session/heads-chains-frames.safetensors
registry=docs/results/twenty-ninth-session/grounding-home.yaml
log="$out/perturbed-$arm.jsonl"
mkdir -p "$out/traces"
touch "$log"
for perturb in close drop move; do
  for seed in 0 1 2 3; do
    grep -q "\"perturb\": \"$perturb\", \"seed\": $seed," "$log" && continue
    ember-tamp run --goal goals/organize-desk.pddl --executor oracle --grounding classifiers --heads "$heads" \
        --registry "$registry" --ground-at "$where" --objects test --seed "$seed" --perturb "$perturb" --json \
        --trace "$out/traces/perturbed-$arm-$perturb-$seed.jsonl" 2>/dev/null |
      python -c 'import json,sys; r=json.load(sys.stdin); keep=("success","believed_success","skills_executed","replans","steps","budget","events"); print(json.dumps({"perturb": sys.argv[1], "seed": int(sys.argv[2]), "arm": sys.argv[3], **{k: r[k] for k in keep}}))' "$perturb" "$seed" "$arm" >> "$log"
  done
done
