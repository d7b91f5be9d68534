#!/usr/bin/env bash
# Certified escape verdicts (issue 13) and their cost against the reference run.
#   bench/certified_escape.sh QWELL tables   - writes tables/certified/fig13.json, fig14.json
#                                              (qwell escape --certify; Fig. 13 takes ~10 min on one core)
#   bench/certified_escape.sh QWELL bench    - wall time of the reference verdict alone and with --certify
#                                              for an early escape, a no-escape run to T = 300, and Fig. 14
set -euo pipefail
qwell=${1:?usage: certified_escape.sh path/to/qwell tables|bench}
mode=${2:-bench}
here=$(cd "$(dirname "$0")/.." && pwd)
case "$mode" in
  tables)
    out="$here/tables/certified"
    mkdir -p "$out"
    run() {  # name Omega f T
      "$qwell" escape --Omega "$2" --f "$3" --T "$4" --certify --format json > "$out/$1.json.tmp" || true
      mv "$out/$1.json.tmp" "$out/$1.json"
    }
    run fig14 1.184 0.25 2000
    run fig13 1.115 0.219 2000
    ;;
  bench)
    for point in "1.1 0.225 40" "1.184 0.19 300" "1.184 0.25 2000"; do
      set -- $point
      t0=$(date +%s.%N)
      "$qwell" escape --Omega "$1" --f "$2" --T "$3" --format json > /dev/null
      t1=$(date +%s.%N)
      "$qwell" escape --Omega "$1" --f "$2" --T "$3" --certify --format json > /dev/null || true
      t2=$(date +%s.%N)
      python3 -c "r=$t1-$t0; c=$t2-$t1-r; print(f'Omega=$1 f=$2 T=$3: reference {r:.2f} s, certified {c:.2f} s, ratio {c/r:.2f}')"
    done
    ;;
  *) echo "mode: tables or bench" >&2; exit 2 ;;
esac
