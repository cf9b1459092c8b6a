#!/usr/bin/env bash
# Trains a default policy for the demo on one of its databases and installs it in web/public/policies/.
# The commands and the figures of the shipped policies are in docs/POLICIES.md.
#   scripts/train-default-policy.sh plane|obstacles     the synthesized set: policies/<env>.onnx
#   scripts/train-default-policy.sh plane|obstacles cmu the CMU set: policies/<env>-<database id>.onnx
set -euo pipefail
cd "$(dirname "$0")/.."
env=${1:?usage: scripts/train-default-policy.sh plane|obstacles [default|cmu]}
set_name=${2:-default}
db=web/public/data/$set_name.mmrldb
[ -f "$db" ] || scripts/make-demo-data.sh
mmrl() { build/native/mmrl "$@"; }
mkdir -p web/public/policies
case "$set_name/$env" in
  default/plane)
    # The paper's reward less the jump of the character feature at each transition (transition_penalty:
    # what makes feet slide and the root jerk) and turns faster than 1.5 rad/s (docs/POLICIES.md, "plane").
    mmrl train --env plane --steps 1000000 --threads 1 --seed 1 --set transition_penalty=3.5 \
      --set yaw_rate_penalty=1 --set yaw_rate_limit=1.5 --db "$db" --out runs/plane-default
    cp runs/plane-default/policy.onnx web/public/policies/plane.onnx ;;
  default/obstacles)
    # The planner-taught recipe (configs/obstacles.json: 2 threads), 3 M steps, the sensor read by two
    # convolutions (encoder conv; docs/POLICIES.md, "Obstacles").
    mmrl train --env obstacles --config configs/obstacles.json --set encoder=conv --seed 2 --db "$db" \
      --out runs/obstacles-default
    cp runs/obstacles-default/policy.onnx web/public/policies/obstacles.onnx ;;
  cmu/plane)
    # The transition term, lighter, a cost on the speed it arrives at (the CMU stops need room to come to
    # rest) and on turns faster than 1.2 rad/s (this data turns slower; docs/POLICIES.md, "plane on the CMU set").
    id=$(mmrl db info "$db" | awk '/^id /{print $2}')
    mmrl train --env plane --steps 1000000 --threads 1 --seed 1 --set transition_penalty=1 \
      --set arrival_speed_penalty=1 --set yaw_rate_penalty=2 --set yaw_rate_limit=1.2 --db "$db" --out runs/plane-cmu
    cp runs/plane-cmu/policy.onnx "web/public/policies/plane-$id.onnx" ;;
  cmu/obstacles)
    # The planner-taught recipe (step 1 of the synthesized set's) cut to 1 M steps, the cloning term fading
    # over all of them; the page plays it with its run-time search (docs/POLICIES.md, "obstacles on the CMU set").
    id=$(mmrl db info "$db" | awk '/^id /{print $2}')
    mmrl train --env obstacles --config configs/obstacles.json --seed 2 --steps 1000000 --set bc_steps=1000000 \
      --db "$db" --out runs/obstacles-cmu
    cp runs/obstacles-cmu/policy.onnx "web/public/policies/obstacles-$id.onnx" ;;
  *) echo "unknown env/data set '$set_name/$env' (plane or obstacles; default or cmu)" >&2; exit 2 ;;
esac
