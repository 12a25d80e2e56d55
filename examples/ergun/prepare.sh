#!/usr/bin/env bash
# The bed and the mesh of examples/ergun: random loose positions, their DEM settling onto the
# distributor (settle.toml, ~80 s on 2 cores) and the column's mesh. Then
#   riley run case.toml --output out/ergun
# Usage: examples/ergun/prepare.sh [RILEY]   (default: build/bin/riley of this checkout)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
riley="${1:-$here/../../build/bin/riley}"
cd "$here"
python3 initial_positions.py --bottom 0.01
"$riley" run settle.toml --output out/settle --quiet
cp out/settle/trajectories.csv packing.csv.tmp && mv packing.csv.tmp packing.csv
./mesh.sh
echo "prepare: packing.csv (the settled bed) and column.msh are ready"
