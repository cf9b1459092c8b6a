#!/usr/bin/env bash
# The demo's database: synthesized (seed 1, 2 minutes, mirrored) by the native build, so its bytes —
# and its id, which the shipped policies are tied to — are the ones the policies were trained on.
# (Synthesis in wasm runs through another libm and is not bit-identical; see tests/node/wasm_parity.)
set -euo pipefail
cd "$(dirname "$0")/.."
out=web/public/data/default.mmrldb
if [ ! -f "$out" ] || [ build/native/mmrl -nt "$out" ]; then
  mkdir -p "$(dirname "$out")"
  build/native/mmrl db build --synth --seed 1 --minutes 2 --out "$out" > build/logs/demo-data.log
fi
echo "demo data: $out ($(du -h "$out" | cut -f1))"
