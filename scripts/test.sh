#!/usr/bin/env bash
# Runs every test: native (ctest), sanitizer builds of the core suites (ASan + UBSan, TSan), the fuzzers
# on their seed corpora, WebAssembly (node --test) and browser (playwright-core + chromium, with a soak).
# Set-up included, so a fresh Debian 12 clone needs nothing else. Ends with one summary line.
#   scripts/test.sh [--long]   --long: 10 min page soak, 5 min per fuzzer (default 60 s, 20 s)
set -uo pipefail
cd "$(dirname "$0")/.."
source scripts/env.sh
mkdir -p build/logs
if [ "${1:-}" = "--long" ]; then
  export MMRL_SOAK_SECONDS=${MMRL_SOAK_SECONDS:-600} MMRL_FUZZ_SECONDS=${MMRL_FUZZ_SECONDS:-300}
fi

scripts/setup.sh || { echo "test: set-up failed"; exit 1; }

passed=0; failed=0; skipped=0; broken=(); t_all=$SECONDS
count_ctest() {  # "100% tests passed, 0 tests failed out of 57"; skipped tests are listed as "(Skipped)"
  local line; line=$(grep -E "tests passed, [0-9]+ tests failed out of [0-9]+" "$1" | tail -1)
  [ -n "$line" ] || return 1
  local total fail skip; total=$(sed -E 's/.*out of ([0-9]+).*/\1/' <<<"$line"); fail=$(sed -E 's/.* ([0-9]+) tests failed.*/\1/' <<<"$line")
  skip=$(grep -cE "^\s+[0-9]+ - .*\(Skipped\)$" "$1")
  passed=$((passed + total - fail - skip)); failed=$((failed + fail)); skipped=$((skipped + skip))
}
count_node() {   # node --test TAP summary: "# pass N" / "# fail N" / "# skipped N"
  local p f s; p=$(grep -E "^# pass [0-9]+" "$1" | tail -1 | awk '{print $3}'); f=$(grep -E "^# fail [0-9]+" "$1" | tail -1 | awk '{print $3}')
  s=$(grep -E "^# skipped [0-9]+" "$1" | tail -1 | awk '{print $3}')
  [ -n "$p" ] || return 1
  passed=$((passed + p)); failed=$((failed + ${f:-0})); skipped=$((skipped + ${s:-0}))
}
phase() { echo "== $1"; t_phase=$SECONDS; }
took() { echo "   ($((SECONDS - t_phase)) s)"; }

phase "native build"
if scripts/build-native.sh > build/logs/build-native.log 2>&1 && scripts/make-demo-data.sh; then
  took; phase "native tests (ctest)"
  ctest --test-dir build/native --output-on-failure -j"$MMRL_JOBS" 2>&1 | tee build/logs/ctest.log | grep -vE "^\s+(Start|[0-9]+/[0-9]+ Test)" || true
  count_ctest build/logs/ctest.log || broken+=("ctest produced no summary")
  took
else
  tail -40 build/logs/build-native.log; broken+=("native build failed")
fi

for kind in asan tsan; do
  phase "sanitizer build and ctest: $kind"
  scripts/sanitize.sh "$kind" > "build/logs/ctest-$kind.log" 2>&1
  grep -E "tests passed|\(Failed\)|\(Skipped\)|ERROR: |runtime error" "build/logs/ctest-$kind.log" | head -20
  count_ctest "build/logs/ctest-$kind.log" || { tail -20 "build/logs/ctest-$kind.log"; broken+=("$kind run produced no summary"); }
  took
done

phase "fuzzers (libFuzzer + ASan + UBSan, ${MMRL_FUZZ_SECONDS:-20} s each)"
if scripts/build-fuzz.sh > build/logs/build-fuzz.log 2>&1; then
  scripts/fuzz.sh 2>&1 | tee build/logs/fuzz.log
  passed=$((passed + $(grep -c "no crash$" build/logs/fuzz.log))); failed=$((failed + $(grep -cE "FAILED|is missing" build/logs/fuzz.log)))
else
  tail -40 build/logs/build-fuzz.log; broken+=("fuzz build failed")
fi
took

# Test files are named, not their folder: Node.js 22 takes a folder argument as a module to run.
phase "wasm build"
if scripts/build-wasm.sh > build/logs/build-wasm.log 2>&1; then
  took; phase "node tests"
  node --test --test-reporter=tap tests/node/*.test.mjs 2>&1 | tee build/logs/node.log | tail -12
  count_node build/logs/node.log || broken+=("node tests produced no summary")
  took
else
  tail -40 build/logs/build-wasm.log; broken+=("wasm build failed")
fi

if [ -d tests/browser ]; then
  phase "web build"
  if npm run -s build:web > build/logs/build-web.log 2>&1; then
    took; phase "browser tests (soak ${MMRL_SOAK_SECONDS:-60} s)"
    node --test --test-reporter=tap --test-concurrency=1 tests/browser/*.test.mjs 2>&1 | tee build/logs/browser.log | grep -E "^# (soak|Subtest)|soak " | head -3
    tail -12 build/logs/browser.log
    count_node build/logs/browser.log || broken+=("browser tests produced no summary")
    took
  else
    tail -40 build/logs/build-web.log; broken+=("web build failed")
  fi
fi

for b in "${broken[@]}"; do echo "test: $b"; failed=$((failed + 1)); done
((skipped)) && echo "test: $skipped skipped (a data set they need is missing: see the ctest logs)"
echo "test: $((SECONDS - t_all)) s in all"
echo "tests: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
