#!/usr/bin/env bash
# The README's main job: train GIN on the built-in default scenario with a short budget, then
# evaluate and export it. Usage: scripts/quickstart.sh [STEPS [SEED]] (default 3000 env steps,
# the config's seed 1).
set -euo pipefail
cd "$(dirname "$0")/.."
steps=${1:-3000}
seed_args=()
if [ $# -ge 2 ]; then seed_args=(--set seed="$2"); fi
gin=./build/release/experiments/gin
run=runs/quickstart-$(date +%Y%m%d-%H%M%S)-$$  # the pid: two started in the same second do not collide
$gin train experiments/configs/gin.yaml --run-dir "$run" \
  --set train.total_steps="$steps" --set train.random_steps=1000 --set train.update_after=1000 \
  --set eval.every_steps=1000 --set eval.episodes=5 --set train.checkpoint_every=1000 \
  "${seed_args[@]}"
$gin eval "$run" --episodes 5
$gin export "$run"
./build/release/experiments/gin-drive "$run/export/policy.pt" --config "$run/config.yaml" --episodes 1
echo
echo "run directory: $run"
echo "  config.yaml log.txt train.csv eval.csv eval.json checkpoints/{latest,best} export/{policy.pt,predictor.pt,spec.json}"
