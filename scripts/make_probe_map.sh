#!/usr/bin/env bash
# Generates the map of the probe scenarios, data/maps/probe.net.xml, with SUMO's netgenerate.
#
# A 3x3 grid of one-lane roads (150 m blocks, 13.89 m/s, priority junctions): the probes drive
# the middle row west to east, A1B1 then B1C1 (300 m through the four-way junction B1), and the
# crossing probe sends traffic along the middle column (B0B1, B1B2 and back). Deterministic for
# the same options; the result is committed. Re-run after changing the options.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
OUT="${1:-$ROOT/data/maps/probe.net.xml}"
"$(dirname "${BASH_SOURCE[0]}")/grid_map.sh" "$OUT" \
  --grid.number 3 \
  --grid.length 150 \
  --default.lanenumber 1
echo "make_probe_map.sh: wrote $OUT"
