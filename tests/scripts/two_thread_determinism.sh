#!/usr/bin/env bash
# Two GIN training runs with the same config and seed on two torch threads, then a comparison
# of what they wrote (train.csv, eval.csv). Slow (minutes); not part of ctest.
#   tests/scripts/two_thread_determinism.sh [GIN_BINARY] [STEPS] [CONFIG]
# Default: the CPU preset (experiments/configs/gin.yaml, batch 128, N 10, H 12, 64 channels) so
# that products are large enough for torch to split them across threads.
# Prints, per file, "identical" or the first differing line of each run. Exit 0 either way
# (this measures, it does not judge); exit 2 when a run fails.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
gin="${1:-$here/../../build/release/experiments/gin}"
steps="${2:-1500}"
config="${3:-$here/../../experiments/configs/gin.yaml}"
work="$(mktemp -d /tmp/gin_two_threads.XXXXXX)"
common=(train "$config" --set "train.total_steps=$steps" --set train.threads=2
        --set train.update_after=500 --set eval.every_steps=750 --set eval.episodes=3
        --set "train.checkpoint_every=$steps")
echo "gin: $gin; $config; $steps steps, train.threads=2, OPENBLAS_NUM_THREADS=${OPENBLAS_NUM_THREADS:-unset, gin holds it at 1}"
for run in a b; do
  start=$(date +%s)
  "$gin" "${common[@]}" --run-dir "$work/$run" > "$work/$run.log" 2>&1 || { echo "run $run failed:"; tail -5 "$work/$run.log"; exit 2; }
  echo "run $run: $(( $(date +%s) - start )) s, $(wc -l < "$work/$run/train.csv") lines in train.csv"
done
for f in train.csv eval.csv; do
  if cmp -s "$work/a/$f" "$work/b/$f"; then
    echo "$f: identical"
  else
    line=$(cmp "$work/a/$f" "$work/b/$f" | sed -n 's/.* line \([0-9]*\).*/\1/p')
    echo "$f: differs from line $line"
    echo "  header: $(head -1 "$work/a/$f")"
    echo "  a: $(sed -n "${line}p" "$work/a/$f")"
    echo "  b: $(sed -n "${line}p" "$work/b/$f")"
  fi
done
if /usr/bin/python3 -c "import torch" 2> /dev/null; then
  echo "checkpoint tensors: $(/usr/bin/python3 "$here/compare_checkpoints.py" \
    "$work/a/checkpoints/latest/agent.pt" "$work/b/checkpoints/latest/agent.pt")"
else
  echo "checkpoint tensors: not compared (/usr/bin/python3 has no torch)"
fi
echo "run directories: $work"
