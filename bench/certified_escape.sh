#!/usr/bin/env bash
# Certified escape verdicts (issue 13) and their cost against the reference run.
#   bench/certified_escape.sh QWELL tables   - writes tables/certified/fig13.json, fig14.json
#                                              (qwell escape --certify; Fig. 13 takes ~10 min on one core)
#   bench/certified_escape.sh QWELL fig15    - writes tables/certified/fig15_T300.csv and its summary: the
#                                              Fig. 15(a) grid of tables/simulation at T = 300, certified, one
#                                              Omega line per shard (~15 min on one core); the shards
#                                              concatenate to the unsharded scan's bytes
#   bench/certified_escape.sh QWELL bench    - wall time of the reference verdict alone and with --certify for
#                                              the issue's classes: early escape (t ~ 28), Fig. 14 (t ~ 109),
#                                              late escape (Fig. 13, t ~ 1820) and no escape to T = 2000
#                                              (the last two are minutes each)
#   bench/certified_escape.sh QWELL quick    - the bench without the two long classes
#   bench/certified_escape.sh QWELL digits   - digits against T: at fixed certified digits D, how long the
#                                              enclosure stays narrower than 1e-6 (enclosed_until), for
#                                              three points; no reference run (--integrator taylor-double)
set -euo pipefail
qwell=${1:?usage: certified_escape.sh path/to/qwell tables|fig15|bench|quick|digits}
mode=${2:-bench}
here=$(cd "$(dirname "$0")/.." && pwd)
out="$here/tables/certified"
timed() {  # Omega f T: the reference alone, then with --certify
  local t0 t1 t2 digits
  t0=$(date +%s.%N)
  "$qwell" escape --Omega "$1" --f "$2" --T "$3" --format json > /dev/null || true
  t1=$(date +%s.%N)
  digits=$("$qwell" escape --Omega "$1" --f "$2" --T "$3" --certify --format json |
           python3 -c "import json,sys; j=json.load(sys.stdin); print(j['certified_verdict'], j['certified_digits_used'])" || true)
  t2=$(date +%s.%N)
  python3 -c "r=$t1-$t0; c=$t2-$t1-r; print(f'Omega=$1 f=$2 T=$3: reference {r:.2f} s, certified {c:.2f} s ($digits digits), ratio {c/r:.2f}')"
}
case "$mode" in
  tables)
    mkdir -p "$out"
    run() {  # name Omega f T
      "$qwell" escape --Omega "$2" --f "$3" --T "$4" --certify --format json > "$out/$1.json.tmp" || true
      mv "$out/$1.json.tmp" "$out/$1.json"
    }
    run fig14 1.184 0.25 2000
    run fig13 1.115 0.219 2000
    ;;
  fig15)
    # The grid of scripts/simulation-tables.sh (grid300); shard k is the k-th Omega line (17 points).
    mkdir -p "$out"
    tmp=$(mktemp -d)
    for k in 1 2 3 4 5 6 7 8 9; do
      "$qwell" escape-scan --quiet --Omega 1.10:1.18:9 --f 0.18:0.26:17 --T 300 --certify --threads 1 \
        --shard $k/9 --out "$tmp/rows_$k.csv" --summary "$tmp/summary_$k.csv" || [ $? -eq 1 ]
    done
    { cat "$tmp/rows_1.csv"; for k in 2 3 4 5 6 7 8 9; do tail -n +2 "$tmp/rows_$k.csv"; done; } > "$out/fig15_T300.csv.tmp"
    { cat "$tmp/summary_1.csv"; for k in 2 3 4 5 6 7 8 9; do tail -n +2 "$tmp/summary_$k.csv"; done; } > "$out/fig15_T300_summary.csv.tmp"
    mv "$out/fig15_T300.csv.tmp" "$out/fig15_T300.csv"
    mv "$out/fig15_T300_summary.csv.tmp" "$out/fig15_T300_summary.csv"
    rm -rf "$tmp"
    ;;
  bench|quick)
    timed 1.1 0.225 40        # early escape, t ~ 28
    timed 1.184 0.19 300      # no escape to T = 300
    timed 1.184 0.25 2000     # Fig. 14: escape at t ~ 109
    if [ "$mode" = bench ]; then
      timed 1.115 0.219 2000  # Fig. 13: late escape, t ~ 1820 (minutes)
      timed 1.1 0.23 2000     # no escape to T = 2000 (minutes)
    fi
    ;;
  digits)
    echo "Omega,f,digits,certified_verdict,enclosed_until"
    for point in "1.115 0.219" "1.1 0.23" "1.184 0.25"; do
      set -- $point
      for d in 20 30 40; do
        "$qwell" escape --Omega "$1" --f "$2" --T 2000 --integrator taylor-double --certify --certify-digits $d \
          --format json | python3 -c "
import json, sys
j = json.load(sys.stdin)
print(f\"$1,$2,$d,{j['certified_verdict']},{float(j['enclosed_until']):.1f}\")" || true
      done
    done
    ;;
  *) echo "mode: tables, fig15, bench, quick or digits" >&2; exit 2 ;;
esac
