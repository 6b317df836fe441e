#!/usr/bin/env bash
# Writes a SUMO grid network with the options every map of this project shares (3.2 m lanes at
# 13.89 m/s, priority junctions, no turnarounds, seed 1) plus the given ones, then drops the
# generator's provenance comment (it holds the absolute output path and the tool version) so
# that the committed file is byte-identical wherever it is made. netgenerate is deterministic for
# the same options. Usage: scripts/grid_map.sh OUT [NETGENERATE_OPTION...]
set -euo pipefail

OUT="$1"
shift
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"

netgenerate \
  --grid \
  "$@" \
  --default.lanewidth 3.2 \
  --default.speed 13.89 \
  --default-junction-type priority \
  --no-turnarounds true \
  --seed 1 \
  --output.street-names false \
  --no-warnings true \
  --output-file "$OUT"

sed -i '/^<!-- generated on/,/^-->/d' "$OUT"
