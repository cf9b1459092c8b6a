#!/usr/bin/env bash
# Sanitizer builds of the ctest suites (clang): `asan` = ASan + UBSan on the core's suites (the tree configured
# without the native part, so every suite tests/CMakeLists.txt adds outside it, the public Debian BVH check too;
# ppo, eval, dist and cli link the Debian libtorch, which is not built with the sanitizers), `tsan` = ThreadSanitizer on the
# search suite's batch search (the code that runs on threads; the other search tests take minutes under
# TSan and start no thread).
# Each builds into build/<kind>, runs ctest there and ends with ctest's summary line.
#   scripts/sanitize.sh asan|tsan [ctest args...]
set -uo pipefail
cd "$(dirname "$0")/.."
source scripts/env.sh
kind=${1:?usage: scripts/sanitize.sh asan|tsan [ctest args]}; shift
if command -v ccache >/dev/null && [ -z "${CMAKE_CXX_COMPILER_LAUNCHER:-}" ]; then
  export CMAKE_CXX_COMPILER_LAUNCHER=ccache CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD}
fi
case "$kind" in
  asan) flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
        targets=(all)   # what the core configures: a new suite is built and run without being listed here
        select=() ;;
  tsan) flags="-fsanitize=thread -fno-omit-frame-pointer"
        targets=(mmrl_search_tests)
        select=(-L "^search$" -R "batch search") ;;
  *) echo "sanitize: unknown kind '$kind' (asan or tsan)"; exit 2 ;;
esac
dir=build/$kind
cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DMMRL_BUILD_NATIVE=OFF >/dev/null || exit 1
cmake --build "$dir" -j"$MMRL_JOBS" --target "${targets[@]}" > "$dir.build.log" 2>&1 || { tail -30 "$dir.build.log"; exit 1; }
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:strict_string_checks=1:check_initialization_order=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export TSAN_OPTIONS=${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1}
ctest --test-dir "$dir" --output-on-failure -j"$MMRL_JOBS" "${select[@]}" "$@"
