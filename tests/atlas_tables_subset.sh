#!/usr/bin/env bash
# The committed atlas (tables/atlas/) is what the committed code computes: a
# few of its chunks (a few seconds' worth, listed below) are deleted from a copy
# along with every assembled layer file, and scripts/atlas-tables.sh --resume
# recomputes them; the copy must then be byte-identical to the committed folder
# (so the layer files are re-assembled from the chunks identically, too).
# Usage: atlas_tables_subset.sh QWELL SOURCE_DIR
set -euo pipefail
qwell=$1
source_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp -r "$source_dir/tables/atlas" "$work/atlas"
rm -f "$work/atlas/README.md"
# Cheap chunks: an Omega column with early escapes, one point's phase ensemble, two line levels.
chunks=(escape-00010 ensemble-00170 lines-00000 lines-00001)
for c in "${chunks[@]}"; do
  [ -f "$work/atlas/chunks/$c.csv" ] || { echo "FAIL: tables/atlas/chunks/$c.csv is not committed"; exit 1; }
  rm "$work/atlas/chunks/$c.csv"
done
find "$work/atlas" -maxdepth 1 -name '*.csv' -delete
bash "$source_dir/scripts/atlas-tables.sh" "$qwell" "$work/atlas" --quiet
diff -r --exclude=README.md "$source_dir/tables/atlas" "$work/atlas"
echo "recomputed ${chunks[*]}: identical"
