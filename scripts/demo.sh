#!/usr/bin/env bash
# The main job: set-up, build the core natively and to WebAssembly, make sure the policies of both data
# sets exist (train what is missing), build the web demo and serve it on localhost.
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

# Every shipped policy is in the repository; one that is missing (a fresh data set, a deleted file) is
# trained here, the time it takes printed first (docs/POLICIES.md has the recipes and their figures).
cmu_id=$(build/native/mmrl db info web/public/data/cmu.mmrldb | awk '/^id /{print $2}')
need() {  # file task set minutes
  [ -f "web/public/policies/$1" ] && return
  echo "== no $2 policy for the $3 set ($1): training it (about $4 min on this kind of machine; see docs/POLICIES.md)"
  scripts/train-default-policy.sh "$2" "$3"
}
need plane.onnx plane default 4
need "plane-$cmu_id.onnx" plane cmu 9
need obstacles.onnx obstacles default 30
need "obstacles-$cmu_id.onnx" obstacles cmu 10

echo "== web build";     npm run -s build:web
echo "== serving"
exec npm run -s serve -- --port "$PORT"
