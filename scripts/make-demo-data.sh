#!/usr/bin/env bash
# The demo's databases, built by the native CLI so their bytes - and their ids, which the shipped policies
# are tied to - are the ones the policies were trained on.
# - default.mmrldb: synthesized (seed 1, 2 minutes, mirrored). (Synthesis in wasm runs through another libm
#   and is not bit-identical; see tests/node/wasm_parity.)
# - cmu.mmrldb: the CMU set shipped in data/cmu (subject 16 on its rig first: the target every other
#   subject is retargeted onto), mirrored.
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p web/public/data build/logs
out=web/public/data/default.mmrldb
if [ ! -f "$out" ] || [ build/native/mmrl -nt "$out" ]; then
  build/native/mmrl db build --synth --seed 1 --minutes 2 --out "$out" > build/logs/demo-data.log
fi
echo "demo data: $out ($(du -h "$out" | cut -f1))"
cmu=web/public/data/cmu.mmrldb
if [ ! -f "$cmu" ] || [ build/native/mmrl -nt "$cmu" ] || [ -n "$(find data/cmu -newer "$cmu" -print -quit)" ]; then
  build/native/mmrl db build --bvh data/cmu/cmu16 data/cmu/cmu-mb --out "$cmu" > build/logs/cmu-data.log
fi
echo "demo data: $cmu ($(du -h "$cmu" | cut -f1), id $(build/native/mmrl db info "$cmu" | awk '/^id /{print $2}'))"
