#!/bin/bash
# compare_tables.py can fail: on the committed tables, a changed digit and a
# grown radius are refused, a shrunk radius passes (as does the unchanged copy).
# Usage: compare_tables_selftest.sh SOURCE_DIR
set -u
source_dir=$1
tool="/usr/bin/python3 $source_dir/tests/compare_tables.py"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir "$work/new"
for f in constants.csv tables.json README.md; do cp "$source_dir/tables/$f" "$work/new/"; done
committed="$work/committed"
mkdir "$committed"
cp "$work/new/"* "$committed/"
fail=0
expect() {  # expect pass|fail WHAT
  local want=$1 what=$2 got=pass
  $tool "$committed" "$work/new" > "$work/out" 2>&1 || got=fail
  if [ "$got" != "$want" ]; then
    echo "compare_tables.py: expected $want for $what, got $got:"; cat "$work/out"; fail=1
  fi
}
expect pass "an identical copy"
# K_inv_sqrt2's radius, 3.5e-25, in all three files.
sed -i 's/3\.5e-25/3.4e-25/' "$work/new/"*
expect pass "a smaller radius"
sed -i 's/3\.4e-25/3.6e-25/' "$work/new/"*
expect fail "a larger radius"
cp "$committed/"* "$work/new/"
sed -i 's/1\.854074677301371918433850/1.854074677301371918433851/' "$work/new/constants.csv"
expect fail "a changed last digit"
cp "$committed/"* "$work/new/"
rm "$work/new/README.md"
expect fail "a missing file"
exit $fail
