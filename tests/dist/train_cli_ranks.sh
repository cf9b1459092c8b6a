#!/usr/bin/env bash
# `mmrl train --nproc 2` end to end on the plane task (a few iterations): the same seed and world
# size give the same run twice, a --resume of it too, and a local rank killed mid-run is named by
# rank 0, which stops instead of waiting; `mmrl bench train --data-parallel --nproc 2` runs and
# prints its figures. Usage: train_cli_ranks.sh MMRL WORKDIR
set -uo pipefail
mmrl=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }
# Small: 2 ranks x 16 envs x 32 steps = 1024 steps an iteration; the eval is cut to 10 episodes.
common=(--threads 1 --nproc 2 --quiet --cache "$work/cache" --dist-timeout 10
        --set num_envs=32 --set eval_episodes=10)
curve() { cut -d, -f1,2,4- "$1/log.csv"; }  # everything but the wall clock

"$mmrl" train --out "$work/a" --steps 4096 "${common[@]}" > "$work/a.out" 2>&1 || { cat "$work/a.out"; fail "run a"; }
"$mmrl" train --out "$work/b" --steps 4096 "${common[@]}" > "$work/b.out" 2>&1 || { cat "$work/b.out"; fail "run b"; }
[ "$(wc -l < "$work/a/log.csv")" -eq 5 ] || fail "run a logged $(wc -l < "$work/a/log.csv") lines, not a header and 4 iterations"
grep -q "2 ranks x 16 envs" "$work/a.out" || fail "run a did not say it ran 2 ranks x 16 envs"
diff <(curve "$work/a") <(curve "$work/b") || fail "two runs with the same seed and world size differ"
echo "same seed, 2 ranks: the same 4 iterations twice"

# --resume: both runs continue to 8 iterations from their checkpoints, and stay equal.
for r in a b; do
  "$mmrl" train --out "$work/$r" --steps 8192 --resume --threads 1 --nproc 2 --quiet --cache "$work/cache" \
    > "$work/$r.resume.out" 2>&1 || { cat "$work/$r.resume.out"; fail "resume $r"; }
done
[ "$(wc -l < "$work/a/log.csv")" -eq 9 ] || fail "the resumed run logged $(wc -l < "$work/a/log.csv") lines, not 9"
diff <(curve "$work/a") <(curve "$work/b") || fail "the resumed runs differ"
echo "resumed over 2 ranks: the same 8 iterations twice"

# A killed rank: rank 1 (rank 0's child) gets SIGKILL once training runs; rank 0 must name it.
"$mmrl" train --out "$work/k" --steps 10000000 "${common[@]}" > "$work/k.out" 2>&1 &
pid=$!
for _ in $(seq 600); do [ -s "$work/k/log.csv" ] && break; sleep 0.1; done
child=$(pgrep -P "$pid" | head -1)
[ -n "$child" ] || { kill -9 "$pid"; fail "no rank 1 child of $pid"; }
kill -9 "$child"
start=$(date +%s.%N)
for _ in $(seq 300); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
if kill -0 "$pid" 2>/dev/null; then kill -9 "$pid"; fail "rank 0 still runs 30 s after rank 1 was killed"; fi
wait "$pid"; rc=$?
took=$(awk "BEGIN{printf \"%.1f\", $(date +%s.%N) - $start}")
[ "$rc" -ne 0 ] || fail "rank 0 exited 0 after rank 1 was killed"
grep -q "rank 1" "$work/k.out" || { cat "$work/k.out"; fail "rank 0's message does not name rank 1"; }
echo "killed rank 1: rank 0 stopped after ${took} s (exit $rc): $(grep -m1 "rank 1" "$work/k.out")"

# The benchmark over 2 ranks runs and prints its traffic figures (a smoke test: no timing asserted).
"$mmrl" bench train --load idle --data-parallel --nproc 2 --threads 1 --seeds 1 --steps 2048 --cache "$work/cache" \
  --set num_envs=32 --set eval_episodes=10 \
  > "$work/bench.out" 2>&1 || { cat "$work/bench.out"; fail "bench train --data-parallel"; }
grep -q "^rank 1 per iteration: 56 collectives" "$work/bench.out" ||
  { cat "$work/bench.out"; fail "bench train --data-parallel: no rank 1 traffic line"; }
grep -q "^per optimizer update" "$work/bench.out" || fail "bench train --data-parallel: no per-update line"
echo "bench train --data-parallel over 2 ranks: $(grep -m1 '^rank 1 per iteration' "$work/bench.out")"
rm -rf "$work"
