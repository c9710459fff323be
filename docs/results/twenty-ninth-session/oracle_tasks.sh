#!/usr/bin/env bash
# Measure 1 of the protocol: the oracle's skills, grounded by heads H, on OBJECTS, seeds 0-5
# (SEEDS in the environment, e.g. SEEDS="6 7 8 9 10 11", runs others).
#   bash docs/results/twenty-ninth-session/oracle_tasks.sh ARM HEADS OBJECTS OUT_DIR [GOAL ...]
# Appends one JSON line per run to OUT_DIR/oracle-tasks-ARM-OBJECTS.jsonl and writes each trace
# beside it; a run already in the file is skipped, so an interrupted measure resumes. RUN_ARGS
# (the environment) is added to every `ember-tamp run`, e.g. RUN_ARGS="--ground-at end".
set -euo pipefail
arm=$1 heads=$2 objects=$3 out=$4
shift 4
goals=("${@:-organize-desk organize-markers rearrange}")
mkdir -p "$out/traces"
log="$out/oracle-tasks-$arm-$objects.jsonl"
touch "$log"
for goal in ${goals[*]}; do
  for seed in ${SEEDS:-0 1 2 3 4 5}; do
    grep -q "\"goal\": \"$goal\", \"seed\": $seed," "$log" && continue
    trace="$out/traces/$arm-$objects-$goal-$seed.jsonl"
    ember-tamp run --goal "goals/$goal.pddl" --executor oracle --grounding classifiers \
        --heads "$heads" --objects "$objects" --seed "$seed" --json --trace "$trace" ${RUN_ARGS:-} 2>/dev/null |
      python -c 'import json,sys; r=json.load(sys.stdin); keep=("success","believed_success","skills_executed","replans","steps","budget"); print(json.dumps({"goal": sys.argv[1], "seed": int(sys.argv[2]), "arm": sys.argv[3], "heads": sys.argv[4], **{k: r[k] for k in keep}}))' "$goal" "$seed" "$arm" "$heads" >> "$log"
  done
done
