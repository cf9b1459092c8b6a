#!/usr/bin/env bash
# Independent runs spread over 2 local ranks give what one process gives: `mmrl bench train
# --seeds 2` (seed 1 on rank 0, seed 2 on rank 1) and `mmrl experiment ablation` (its 3 runs over
# the 2 ranks), compared line by line without the wall-clock figures. Tiny budgets: this checks
# the spreading, not the learning. Usage: spread_runs_cli.sh MMRL WORKDIR
set -uo pipefail
mmrl=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }
cache=(--cache "$work/cache")

bench=(bench train --load idle --seeds 2 --steps 4096 --threads 1 --set eval_episodes=10 "${cache[@]}")
"$mmrl" "${bench[@]}" > "$work/bench1.out" 2>&1 || { cat "$work/bench1.out"; fail "bench train, 1 process"; }
"$mmrl" "${bench[@]}" --nproc 2 > "$work/bench2.out" 2>&1 || { cat "$work/bench2.out"; fail "bench train --nproc 2"; }
grep -q "seeds spread over 2 ranks" "$work/bench2.out" || fail "bench train --nproc 2 did not spread the seeds"
# Per seed: its iterations' steps, successes and returns, and its verdict (seconds cut off).
seeds() { grep -E "^ *seed [0-9]" "$1" | sed -E 's/[0-9.]+ steps\/s//g; s/[0-9.]+ s( |,|\))/\1/g' | sort; }
[ "$(seeds "$work/bench1.out" | wc -l)" -ge 4 ] || { cat "$work/bench1.out"; fail "bench train printed too little"; }
diff <(seeds "$work/bench1.out") <(seeds "$work/bench2.out") || fail "bench train: seeds over 2 ranks differ from one process"
echo "bench train --seeds 2 over 2 ranks: the same $(seeds "$work/bench1.out" | wc -l) lines as one process"

abl=(experiment ablation --seeds 1 --steps 4096 --threads 1 --eval-episodes 10 "${cache[@]}")
"$mmrl" "${abl[@]}" --out "$work/abl1" > "$work/abl1.out" 2>&1 || { cat "$work/abl1.out"; fail "ablation, 1 process"; }
"$mmrl" "${abl[@]}" --out "$work/abl2" --nproc 2 > "$work/abl2.out" 2>&1 || { cat "$work/abl2.out"; fail "ablation --nproc 2"; }
table() { grep "^| " "$1/results.md" | cut -d'|' -f1-6; }  # without the training wall column
[ "$(table "$work/abl1" | wc -l)" -eq 5 ] || { cat "$work/abl1/results.md"; fail "ablation table missing"; }
diff <(table "$work/abl1") <(table "$work/abl2") || fail "ablation over 2 ranks differs from one process"
for v in ours no_hit_reward no_curriculum; do
  diff <(cut -d, -f1,2,4- "$work/abl1/$v/seed1/log.csv") <(cut -d, -f1,2,4- "$work/abl2/$v/seed1/log.csv") ||
    fail "ablation: $v's log differs over 2 ranks"
  diff "$work/abl1/$v/curve.csv" "$work/abl2/$v/curve.csv" || fail "ablation: $v's curve differs over 2 ranks"
done
echo "experiment ablation over 2 ranks: the same table, logs and curves as one process"
rm -rf "$work"
