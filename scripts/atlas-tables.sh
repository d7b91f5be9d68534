#!/usr/bin/env bash
# Regenerates the committed escape atlas, tables/atlas/ (docs/atlas.md).
#   scripts/atlas-tables.sh [QWELL] [OUT]   defaults: build/qwell, tables/atlas
# Restartable: the run uses --resume, so a killed generation continues where it
# stopped (and a finished OUT is only re-assembled). To start afresh, remove OUT.
# The ctest atlas_tables_subset deletes a few committed chunks from a copy of
# tables/atlas and runs this script on the copy: it must give the same bytes.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
qwell=${1:-$here/build/qwell}
out=${2:-$here/tables/atlas}
# Around (Omega*, f*) = (1.1362, 0.2217): the grid, a phase ensemble per point,
# and two lines of fixed Omega through the SM region.
args=(--Omega 1.05:1.25:11 --f 0.15:0.3:16 --T 100,300
      --ensemble 16 --seed 14 --ensemble-T 100
      --lines 1.13,1.15 --line-f 0.18:0.26 --line-levels 7 --line-T 300)
"$qwell" atlas "${args[@]}" --out "$out" --resume ${QWELL_ATLAS_THREADS:+--threads $QWELL_ATLAS_THREADS} "${@:3}"
