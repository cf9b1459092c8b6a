#!/usr/bin/env bash
# Runs every libFuzzer target of build/fuzz (scripts/build-fuzz.sh) on its committed seed corpus for a
# bounded time and prints the executions per target. New inputs it finds go to build/fuzz/corpus/<target>
# (the committed corpus is only read); a crash is saved to build/fuzz/crashes/<target>/ and fails the run.
#   scripts/fuzz.sh [--seconds N] [target...]   (default 20 s per target; MMRL_FUZZ_SECONDS too)
set -uo pipefail
cd "$(dirname "$0")/.."
seconds=${MMRL_FUZZ_SECONDS:-20}
targets=()
while (($#)); do
  case "$1" in
    --seconds) seconds=$2; shift 2 ;;
    *) targets+=("$1"); shift ;;
  esac
done
((${#targets[@]})) || targets=(bvh database config role_map onnx)
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
failed=0
for t in "${targets[@]}"; do
  bin=build/fuzz/tests/fuzz/fuzz_$t
  [ -x "$bin" ] || { echo "fuzz: $bin is missing (run scripts/build-fuzz.sh)"; failed=1; continue; }
  seeds=tests/fuzz/corpus/$t work=build/fuzz/corpus/$t crashes=build/fuzz/crashes/$t
  extra=()  # seeds kept elsewhere in the tree: the parser's broken-file corpus, the shipped configs
  case "$t" in
    bvh) extra=(tests/bvh/corpus) ;;
    config) extra=(configs) ;;
  esac
  mkdir -p "$work" "$crashes"
  log=build/fuzz/fuzz_$t.log
  dict=tests/fuzz/$t.dict; dict_arg=(); [ -f "$dict" ] && dict_arg=(-dict="$dict")
  "$bin" "$work" "$seeds" "${extra[@]}" "${dict_arg[@]}" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -malloc_limit_mb=1024 -max_len=65536 -print_final_stats=1 -artifact_prefix="$crashes/" > "$log" 2>&1
  rc=$?
  runs=$(grep -E "^stat::number_of_executed_units:" "$log" | awk '{print $2}')
  cov=$(grep -E "#[0-9]+.*(DONE|pulse|NEW|REDUCE)" "$log" | tail -1 | grep -oE "cov: [0-9]+" | awk '{print $2}')
  if [ $rc -eq 0 ]; then
    printf "fuzz %-9s %9s executions in %s s, coverage %s, %s inputs in its working corpus, no crash\n" "$t" "${runs:-?}" "$seconds" "${cov:-?}" \
      "$(ls "$work" | wc -l)"
  else
    failed=1
    printf "fuzz %-9s FAILED after %s executions (see %s; inputs in %s):\n" "$t" "${runs:-?}" "$log" "$crashes"
    grep -E "ERROR: |runtime error|SUMMARY|==ERROR|Test unit written" "$log" | head -8
  fi
done
exit $failed
