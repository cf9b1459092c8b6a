#!/usr/bin/env bash
# Builds the WebAssembly core into build/wasm/mmrl.mjs + mmrl.wasm (idempotent).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/env.sh

# Debian's emscripten ships a prebuilt, frozen system-library cache. A user EM_CACHE starts
# empty (and FROZEN_CACHE forbids filling it), so point it at Debian's prebuilt libraries;
# only the lock file has to be writable.
debian_cache=/usr/share/emscripten/cache
if [ -d "$debian_cache/sysroot" ] && [ ! -e "$EM_CACHE/sysroot_install.stamp" ]; then
  mkdir -p "$EM_CACHE"
  for entry in sysroot build; do
    [ -e "$EM_CACHE/$entry" ] || ln -s "$debian_cache/$entry" "$EM_CACHE/$entry"
  done
  cp "$debian_cache/sysroot_install.stamp" "$EM_CACHE/"
fi

if [ ! -f build/wasm/CMakeCache.txt ]; then
  # The toolchain confines find_package to the emscripten sysroot; Eigen is header-only, so use the host copy.
  emcmake cmake -S . -B build/wasm -G Ninja -DCMAKE_BUILD_TYPE=Release -DEigen3_DIR=/usr/share/eigen3/cmake >/dev/null
fi
cmake --build build/wasm --target mmrl_wasm -j"$MMRL_JOBS"
ls -l build/wasm/mmrl.mjs build/wasm/mmrl.wasm
