#!/usr/bin/env bash
# The main job: set-up, build the core natively and to WebAssembly, make sure the default
# policies exist (train them if not), build the web demo and serve it on localhost.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/env.sh
PORT=${PORT:-8080}

scripts/setup.sh
echo "== native build";  scripts/build-native.sh
mkdir -p build/logs; scripts/make-demo-data.sh
echo "== wasm build";    scripts/build-wasm.sh

# Scripted walk: the matcher on the synthesized default database, printed.
build/native/mmrl walk --db web/public/data/default.mmrldb

if [ ! -f web/public/policies/plane.onnx ]; then
  echo "== no plane policy: training it (about 15 s; see docs/POLICIES.md)"
  scripts/train-default-policy.sh plane
fi
if [ ! -f web/public/policies/obstacles.onnx ]; then
  echo "== no obstacle policy: the obstacle mode offers the baseline (train one: scripts/train-default-policy.sh obstacles)"
fi

echo "== web build";     npm run -s build:web
echo "== serving"
exec npm run -s serve -- --port "$PORT"
