#!/usr/bin/env bash
# Runs every test: native (ctest), WebAssembly (node --test) and browser (playwright-core + chromium).
# Set-up included, so a fresh Debian 12 clone needs nothing else. Ends with one summary line.
set -uo pipefail
cd "$(dirname "$0")/.."
source scripts/env.sh
mkdir -p build/logs

scripts/setup.sh || { echo "test: set-up failed"; exit 1; }

passed=0; failed=0; broken=()
count_ctest() {  # "100% tests passed, 0 tests failed out of 57"
  local line; line=$(grep -E "tests passed, [0-9]+ tests failed out of [0-9]+" "$1" | tail -1)
  [ -n "$line" ] || return 1
  local total fail; total=$(sed -E 's/.*out of ([0-9]+).*/\1/' <<<"$line"); fail=$(sed -E 's/.* ([0-9]+) tests failed.*/\1/' <<<"$line")
  passed=$((passed + total - fail)); failed=$((failed + fail))
}
count_node() {   # node --test TAP summary: "# pass N" / "# fail N"
  local p f; p=$(grep -E "^# pass [0-9]+" "$1" | tail -1 | awk '{print $3}'); f=$(grep -E "^# fail [0-9]+" "$1" | tail -1 | awk '{print $3}')
  [ -n "$p" ] || return 1
  passed=$((passed + p)); failed=$((failed + ${f:-0}))
}

echo "== native build"
if scripts/build-native.sh > build/logs/build-native.log 2>&1 && scripts/make-demo-data.sh; then
  echo "== native tests (ctest)"
  ctest --test-dir build/native --output-on-failure -j"$MMRL_JOBS" 2>&1 | tee build/logs/ctest.log | grep -vE "^\s+(Start|[0-9]+/[0-9]+ Test)" || true
  count_ctest build/logs/ctest.log || broken+=("ctest produced no summary")
else
  tail -40 build/logs/build-native.log; broken+=("native build failed")
fi

# Test files are named, not their folder: Node.js 22 takes a folder argument as a module to run.
echo "== wasm build"
if scripts/build-wasm.sh > build/logs/build-wasm.log 2>&1; then
  echo "== node tests"
  node --test --test-reporter=tap tests/node/*.test.mjs 2>&1 | tee build/logs/node.log | tail -12
  count_node build/logs/node.log || broken+=("node tests produced no summary")
else
  tail -40 build/logs/build-wasm.log; broken+=("wasm build failed")
fi

if [ -d tests/browser ]; then
  echo "== web build"
  if npm run -s build:web > build/logs/build-web.log 2>&1; then
    echo "== browser tests"
    node --test --test-reporter=tap --test-concurrency=1 tests/browser/*.test.mjs 2>&1 | tee build/logs/browser.log | tail -12
    count_node build/logs/browser.log || broken+=("browser tests produced no summary")
  else
    tail -40 build/logs/build-web.log; broken+=("web build failed")
  fi
fi

for b in "${broken[@]}"; do echo "test: $b"; failed=$((failed + 1)); done
echo "tests: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
