#!/usr/bin/env bash
# Recomputes a fixed subset of the committed reference runs in
# tables/simulation/ and requires the rows to be byte-identical: the points
# are chosen to cover an early escape, a late escape, a no-escape and an
# unresolved-free grazing case (README). Usage: simulation_subset.sh QWELL SOURCE_DIR
set -euo pipefail
qwell=$1
tables=$2/tables/simulation
status=0
check() {  # file Omega f T
  local file=$1 Omega=$2 f=$3 T=$4
  local expected actual
  expected=$(grep -E "^$Omega,$f,$T," "$tables/$file" || true)
  if [ -z "$expected" ]; then echo "no committed row $Omega,$f,$T in $file"; status=1; return; fi
  actual=$("$qwell" escape-scan --quiet --Omega "$Omega:$Omega:1" --f "$f:$f:1" --T "$T" | tail -n +2 || true)
  if [ "$actual" != "$expected" ]; then
    echo "row differs ($file):"; echo "  committed:  $expected"; echo "  recomputed: $actual"; status=1
  else
    echo "same: $file $Omega $f $T"
  fi
}
while read -r file Omega f T; do check "$file" "$Omega" "$f" "$T"; done < "$(dirname "$0")/simulation_subset.txt"
exit $status
