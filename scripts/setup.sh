#!/usr/bin/env bash
# Idempotent set-up for a fresh Debian 12 machine: Debian packages, Node.js + npm, npm packages.
# Everything comes from Debian's archive and the npm registry; nothing else downloads.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/env.sh

APT_PACKAGES=(
  build-essential cmake ninja-build pkg-config
  ccache                            # scripts/build-native.sh uses it: cheap rebuilds
  curl ca-certificates              # scripts/setup-node.sh fetches Node.js and npm from the npm registry
  libeigen3-dev catch2 libcli11-dev nlohmann-json3-dev
  libtorch-dev libopenblas0-openmp  # OpenBLAS: libtorch's small-MLP updates are ~6x faster than with reference BLAS
  libgloo-dev                       # libtorch's c10d ProcessGroupGloo (distributed training) includes gloo's headers
  libonnx-dev
  emscripten node-acorn             # Debian's emscripten finds acorn only through NODE_PATH=/usr/share/nodejs
  chromium                          # browser tests (playwright-core drives it; never downloads a browser)
  gnuplot-nox                       # training curves as PNG/SVG
  assimp-testmodels                 # public BVH files the importer is checked on (tests/external)
  clang libclang-rt-14-dev llvm     # fuzzers (libFuzzer) and sanitizer builds (ASan, UBSan, TSan); llvm-symbolizer
)

missing=()
for p in "${APT_PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# libtorch links whatever libblas.so.3 is selected: make sure it is OpenBLAS.
blas_alt=/usr/lib/x86_64-linux-gnu/openblas-openmp/libblas.so.3
if [ -e "$blas_alt" ] && command -v update-alternatives >/dev/null; then
  current=$(readlink -f /etc/alternatives/libblas.so.3-x86_64-linux-gnu 2>/dev/null || true)
  if [ "$current" != "$(readlink -f $blas_alt)" ]; then
    SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
    $SUDO update-alternatives --set libblas.so.3-x86_64-linux-gnu "$blas_alt"
  fi
fi

# Node.js and npm: the machine's when supported, else pinned ones from the npm registry in .tools/.
scripts/setup-node.sh
hash -r

# JavaScript side (three.js, onnxruntime-web, playwright-core, ...). npm ci when the lock matches.
if [ -f package.json ]; then
  stamp=node_modules/.mmrl-stamp
  want=$(sha256sum package.json package-lock.json 2>/dev/null | sha256sum | cut -d' ' -f1)
  if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$want" ]; then
    if [ -f package-lock.json ]; then npm ci --no-audit --no-fund; else npm install --no-audit --no-fund; fi
    echo "$want" > "$stamp"
  fi
fi
echo "setup: ok"
