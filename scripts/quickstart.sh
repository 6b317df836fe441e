#!/usr/bin/env bash
# The README's main job: train GIN on the built-in default scenario with a short budget, then
# evaluate and export it. Usage: scripts/quickstart.sh [STEPS [SEED]] (default 10000 env steps,
# the config's seed 1).
#
# The training is experiments/configs/gin.yaml with demonstrations (docs/ARCHITECTURE.md,
# "Training"): the first 5000 steps are the rule driver's, kept as demonstrations; the actor is
# cloned from them (5000 updates), the critics learn alone for 1000 updates, then GIN trains
# with a quarter of every batch drawn from the demonstrations.
set -euo pipefail
cd "$(dirname "$0")/.."
steps=${1:-10000}
warmup=5000
if [ "$steps" -le "$warmup" ]; then
  echo "quickstart: STEPS must be above the $warmup demonstration steps, got $steps" >&2
  exit 2
fi
seed_args=()
if [ $# -ge 2 ]; then seed_args=(--set seed="$2"); fi
gin=./build/release/experiments/gin
run=runs/quickstart-$(date +%Y%m%d-%H%M%S)-$$  # the pid: two started in the same second do not collide
start=$(date +%s)
$gin train experiments/configs/gin.yaml --run-dir "$run" \
  --set train.total_steps="$steps" --set train.warmup_policy=rule \
  --set train.random_steps=$warmup --set train.update_after=$warmup \
  --set train.clone_updates=5000 --set train.critic_warmup=1000 --set train.demo_share=0.25 \
  --set eval.every_steps=5000 --set eval.episodes=5 --set train.checkpoint_every=5000 \
  "${seed_args[@]}"
$gin eval "$run" --episodes 5
$gin export "$run"
./build/release/experiments/gin-drive "$run/export/policy.pt" --config "$run/config.yaml" --episodes 1
elapsed=$(( $(date +%s) - start ))
# gin eval RUN evaluates the best checkpoint of the training's evaluations (else the latest).
evaluated=$(grep -o '"checkpoint": "[^"]*"' "$run/eval.json" | cut -d'"' -f4)
evaluated_step=$(grep -o '"step": [0-9]*' "$run/eval.json" | head -1 | grep -o '[0-9]*$')
echo
echo "trained: GIN, $steps env steps: $warmup rule-driver demonstration steps, 5000 behaviour-cloning updates, then $((steps - warmup)) steps of GIN training (1000 critic-only updates first)"
echo "evaluated: $evaluated (env step $evaluated_step); every evaluation of the training is in $run/eval.csv"
printf 'wall time: %dm%02ds (training, evaluation, export and the drive)\n' $((elapsed / 60)) $((elapsed % 60))
echo "run directory: $run"
echo "  config.yaml log.txt train.csv eval.csv eval.json checkpoints/{latest,best} export/{policy.pt,predictor.pt,spec.json}"
