#!/usr/bin/env bash
# Configures and builds the native CLI, trainer and tests into build/native.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/env.sh
cmake -S . -B build/native -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build/native -j"$MMRL_JOBS"
