#!/usr/bin/env bash
# Recomputes a fixed subset of the committed reference runs in
# tables/simulation/ and requires the rows to be byte-identical: the points
# are chosen to cover an early escape, a late escape, a no-escape and an
# unresolved-free grazing case (README), and a few points of each simulation
# record's robustness set (issue 24: box ends, the sin forcing of Eq. (4), the
# averaged energy). Usage: simulation_subset.sh QWELL SOURCE_DIR
# Lines of simulation_subset.txt: FILE OMEGA F T [PHASE] (escape-scan rows),
# response FILE OMEGA F PHASE (a response row), averaged FILE OMEGA F PHASE (an averaged-energy row).
set -euo pipefail
qwell=$1
tables=$2/tables/simulation
scripts=$2/scripts
status=0
compare() {  # what expected actual
  if [ -z "$2" ]; then echo "no committed row for $1"; status=1; return; fi
  if [ "$3" != "$2" ]; then
    echo "row differs ($1):"; echo "  committed:  $2"; echo "  recomputed: $3"; status=1
  else
    echo "same: $1"
  fi
}
check() {  # file Omega f T [phase]
  local file=$1 Omega=$2 f=$3 T=$4 phase=${5:-cos}
  local expected actual
  expected=$(grep -E "^$Omega,$f,$T,$phase," "$tables/$file" || true)
  actual=$("$qwell" escape-scan --quiet --Omega "$Omega:$Omega:1" --f "$f:$f:1" --T "$T" --phase "$phase" | tail -n +2 || true)
  compare "$file $Omega $f $T $phase" "$expected" "$actual"
}
check_response() {  # file Omega f phase
  local expected actual
  expected=$(grep -E "^$2,$3," "$tables/$1" || true)
  actual=$("$qwell" response --f "$3" --Omega "$2:$2:1" --phase "$4" | tail -n +2 | sed 's/,jump$/,/' || true)
  compare "$1 $2 $3 $4" "$(echo "$expected" | sed 's/,jump$/,/')" "$actual"
}
check_averaged() {  # file Omega f phase: the averaged-energy row through the script's own reduction
  local expected actual work
  expected=$(grep -E "^$2,$3,$4," "$tables/$1" || true)
  work=$(mktemp -d)
  grep -E "^(Omega|$2,$3,)" "$tables/fig15b_response_f$3$( [ "$4" = sin ] && echo _sin).csv" > "$work/response.csv"
  actual=$(bash "$scripts/simulation-tables.sh" "$qwell" "$work" averaged_one "$work/response.csv" "$4" | tail -n +2 || true)
  rm -rf "$work"
  compare "$1 $2 $3 $4" "$expected" "$actual"
}
while read -r a b c d e; do
  case $a in
    '#'*|'') ;;
    response) check_response "$b" "$c" "$d" "$e" ;;
    averaged) check_averaged "$b" "$c" "$d" "$e" ;;
    *) check "$a" "$b" "$c" "$d" "$e" ;;
  esac
done < "$(dirname "$0")/simulation_subset.txt"
exit $status
