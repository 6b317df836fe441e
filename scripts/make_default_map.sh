#!/usr/bin/env bash
# Generates the built-in default map data/maps/default.net.xml with SUMO's own netgenerate.
#
# A 5x5 urban grid (25 junctions, 100 m blocks, 100 m attached stubs at the border so that
# routes and re-inserted NPCs have room), 2 lanes per direction at 13.89 m/s (50 km/h),
# priority junctions (the straight pair of roads has right of way, the crossing roads yield;
# NPCs may be set to ignore right of way), and junction internal lanes. Priority rather than
# traffic-light junctions: red phases of a static program (about 40 s) would eat most of a 50 s
# episode on a 200 m route. netgenerate is deterministic for the same options; the result is
# committed so that runs do not depend on the installed SUMO version. Re-run after changing the
# options and commit the new file.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
OUT="${1:-$ROOT/data/maps/default.net.xml}"
"$(dirname "${BASH_SOURCE[0]}")/grid_map.sh" "$OUT" \
  --grid.number 5 \
  --grid.length 100 \
  --grid.attach-length 100 \
  --default.lanenumber 2
echo "make_default_map.sh: wrote $OUT"
