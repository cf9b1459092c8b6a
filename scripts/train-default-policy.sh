#!/usr/bin/env bash
# Trains a default policy for the demo on the demo database and installs it in web/public/policies/.
# The commands and the figures of the shipped policies are in docs/POLICIES.md.
set -euo pipefail
cd "$(dirname "$0")/.."
env=${1:?usage: scripts/train-default-policy.sh plane|obstacles}
db=web/public/data/default.mmrldb
case "$env" in
  plane)     args=(--env plane --steps 300000 --threads 1) ;;
  obstacles) args=(--env obstacles --config configs/obstacles.json) ;;  # its config: 2 threads, the planner teacher
  *) echo "unknown env '$env' (plane, obstacles)" >&2; exit 2 ;;
esac
build/native/mmrl train "${args[@]}" --seed 1 --db "$db" --out "runs/$env-default"
mkdir -p web/public/policies
cp "runs/$env-default/policy.onnx" "web/public/policies/$env.onnx"
