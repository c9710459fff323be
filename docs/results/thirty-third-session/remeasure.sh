#!/bin/bash
# Addendum 10 of protocol.md: every Table 1 column, the ceiling and Table 2 measured again on the
# shipped weights, in two processes side by side (one torch thread each):
#   EMBER_TAMP_THREADS=1 bash docs/results/thirty-third-session/remeasure.sh a   # and b, at once
# from the repository root, in the install's environment. Records go beside this file (an
# interrupted run resumes from them); the tables' JSON to runs/s35/.
set -u
mkdir -p runs/s35
D=docs/results/thirty-third-session
A="insert-marker,grasp-from-left-drawer/single,grasp-from-right-drawer/single,grasp-from-desk/single,open-right-drawer,open-cabinet,place-in-cabinet,place-in-right-drawer,close-left-drawer"
B="grasp-from-left-drawer/clutter,grasp-from-right-drawer/clutter,grasp-from-desk/clutter,open-left-drawer,place-on-desk,place-in-left-drawer,close-right-drawer,close-cabinet"
part=$1; rows=$A; [ "$part" = b ] && rows=$B
E="ember-tamp --threads 1"
$E eval skills --methods ember --trials 20 --objects test --rows $rows --log $D/t1-ember-$part.jsonl --out runs/s35/t1-ember-$part.json > /dev/null 2>> runs/s35/re-$part.err
if [ "$part" = a ]; then
  $E eval skills --methods random --trials 20 --objects test --log $D/t1-random.jsonl --out runs/s35/t1-random.json > /dev/null 2>> runs/s35/re-$part.err
  $E eval skills --methods oracle --trials 20 --objects test --log $D/t1-oracle.jsonl --out runs/s35/t1-oracle.json > /dev/null 2>> runs/s35/re-$part.err
  $E eval tasks --methods ember --trials 20 --objects test --goals goals/rearrange.pddl,goals/organize-desk.pddl --log $D/tasks-ember-a.jsonl --out runs/s35/tasks-ember-a.json > /dev/null 2>> runs/s35/re-$part.err
else
  $E eval skills --methods ember-no-dynamics,bee,ember-skill-reward --trials 10 --objects test --log $D/t1-comp.jsonl --out runs/s35/t1-comp.json > /dev/null 2>> runs/s35/re-$part.err
  for g in organize-desk organize-markers rearrange; do for s in 0 1 2 3 4 5; do
    grep -qs "\"goal\": \"$g\", \"seed\": $s," $D/oracle-truth-test.jsonl && continue
    $E run --goal goals/$g.pddl --executor oracle --objects test --seed $s --json 2>/dev/null | python -c 'import json,sys; r=json.load(sys.stdin); print(json.dumps({"goal": sys.argv[1], "seed": int(sys.argv[2]), **{k: r[k] for k in ("success","believed_success","skills_executed","replans","steps","budget")}}))' $g $s >> $D/oracle-truth-test.jsonl
  done; done
  SEEDS="0 1 2 3 4 5" RUN_ARGS="" bash docs/results/twenty-ninth-session/oracle_tasks.sh R4 weights/grounding.safetensors test $D 2>> runs/s35/re-$part.err
  $E eval tasks --methods ember --trials 20 --objects test --goals goals/organize-markers.pddl --log $D/tasks-ember-b.jsonl --out runs/s35/tasks-ember-b.json > /dev/null 2>> runs/s35/re-$part.err
  $E eval tasks --methods ember-no-dynamics,bee,ember-no-replan --trials 3 --objects test --log $D/tasks-comp.jsonl --out runs/s35/tasks-comp.json > /dev/null 2>> runs/s35/re-$part.err
fi
echo done-$part >> runs/s35/re-$part.err
