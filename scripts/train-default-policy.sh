#!/usr/bin/env bash
# Trains a default policy for the demo on the demo database and installs it in web/public/policies/.
# The commands and the figures of the shipped policies are in docs/POLICIES.md.
set -euo pipefail
cd "$(dirname "$0")/.."
env=${1:?usage: scripts/train-default-policy.sh plane|obstacles}
db=web/public/data/default.mmrldb
mmrl() { build/native/mmrl "$@"; }
case "$env" in
  plane)
    mmrl train --env plane --steps 300000 --threads 1 --seed 1 --db "$db" --out runs/plane-default ;;
  obstacles)
    # 1. The planner-taught recipe (configs/obstacles.json: 2 threads), 3 M steps.
    mmrl train --env obstacles --config configs/obstacles.json --seed 2 --db "$db" --out runs/obstacles-base
    # 2-3. Fine-tuned with its own run-time search as the teacher (--init: a new run from that policy),
    # 1 M then 2 M steps.
    ft=(--env obstacles --config configs/obstacles.json --set teacher=search --set learning_rate=0.0003 --db "$db")
    mmrl train "${ft[@]}" --seed 2 --init runs/obstacles-base/checkpoint.pt --steps 1000000 --set bc_steps=1000000 \
      --out runs/obstacles-search1
    mmrl train "${ft[@]}" --seed 3 --init runs/obstacles-search1/checkpoint.pt --steps 2000000 --set bc_steps=2000000 \
      --out runs/obstacles-default ;;
  *) echo "unknown env '$env' (plane, obstacles)" >&2; exit 2 ;;
esac
mkdir -p web/public/policies
cp "runs/$env-default/policy.onnx" "web/public/policies/$env.onnx"
