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
cmu_id=$(build/native/mmrl db info web/public/data/cmu.mmrldb | awk '/^id /{print $2}')
if [ ! -f "web/public/policies/plane-$cmu_id.onnx" ]; then
  echo "== no plane policy for the CMU set ($cmu_id): training it (about 2 min; see docs/POLICIES.md)"
  scripts/train-default-policy.sh plane cmu
fi
if [ ! -f web/public/policies/obstacles.onnx ]; then
  echo "== no obstacle policy: the obstacle mode offers the baseline (train one: scripts/train-default-policy.sh obstacles)"
fi

echo "== web build";     npm run -s build:web
echo "== serving"
exec npm run -s serve -- --port "$PORT"
