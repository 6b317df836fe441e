#!/usr/bin/env bash
# Regenerates tests/data/irregular.net.xml from the node and edge files next to it.
set -euo pipefail
DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
netconvert --node-files "$DIR/irregular.nod.xml" --edge-files "$DIR/irregular.edg.xml" \
  --no-warnings true --output-file "$DIR/irregular.net.xml"
sed -i '/^<!-- generated on/,/^-->/d' "$DIR/irregular.net.xml"
