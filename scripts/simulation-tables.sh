#!/usr/bin/env bash
# Regenerates tables/simulation/ (expensive: reference runs to T = 2000; run
# on a quiet machine, ~1 h on 2 cores). Usage: scripts/simulation-tables.sh QWELL_BINARY [OUT_DIR] [STAGE...]
# Stages: histories escapes grid300 grid1000 grid2000 response peers disagreement (default: all).
set -euo pipefail
# Exit code 1 from a scan means some points are unresolved: a result, kept in the table.
run() { "$@" || [ $? -eq 1 ]; }
qwell=${1:?usage: simulation-tables.sh QWELL_BINARY [OUT_DIR] [STAGE...]}
out=${2:-tables/simulation}
shift $(( $# >= 2 ? 2 : 1 ))
stages=${*:-histories escapes grid300 grid1000 grid2000 response peers disagreement}
mkdir -p "$out"
# The Fig. 15(a) grid around (Omega*, f*) = (1.1362, 0.2217).
grid_fine=(--Omega 1.10:1.18:9 --f 0.18:0.26:17)
grid_coarse=(--Omega 1.10:1.18:5 --f 0.18:0.26:9)
for stage in $stages; do
  case $stage in
    histories)
      "$qwell" simulate --Omega 1.115 --f 0.219 --T 2000 --samples 4001 > "$out/fig13_history.csv.tmp" && mv "$out/fig13_history.csv.tmp" "$out/fig13_history.csv"
      "$qwell" simulate --Omega 1.184 --f 0.25 --T 2000 --samples 4001 > "$out/fig14_history.csv.tmp" && mv "$out/fig14_history.csv.tmp" "$out/fig14_history.csv" ;;
    escapes)
      { "$qwell" escape-scan --quiet --Omega 1.115:1.115:1 --f 0.219:0.219:1 --T 2000
        "$qwell" escape-scan --quiet --Omega 1.184:1.184:1 --f 0.25:0.25:1 --T 2000 | tail -n +2
      } > "$out/fig13_fig14_escape.csv.tmp" && mv "$out/fig13_fig14_escape.csv.tmp" "$out/fig13_fig14_escape.csv" ;;
    grid300)
      run "$qwell" escape-scan --quiet "${grid_fine[@]}" --T 300 --out "$out/fig15a_T300.csv" --summary "$out/fig15a_T300_summary.csv" ;;
    grid1000)
      run "$qwell" escape-scan --quiet "${grid_coarse[@]}" --T 1000 --out "$out/fig15a_T1000.csv" --summary "$out/fig15a_T1000_summary.csv" ;;
    grid2000)
      run "$qwell" escape-scan --quiet "${grid_coarse[@]}" --T 2000 --out "$out/fig15a_T2000.csv" --summary "$out/fig15a_T2000_summary.csv" ;;
    response)
      for f in 0.1 0.25 0.5; do run "$qwell" response --f $f --Omega 0.5:1.5:21 --out "$out/fig15b_response_f$f.csv"; done ;;
    peers)
      for i in taylor-double dopri5 rkf78; do
        run "$qwell" escape-scan --quiet "${grid_fine[@]}" --T 300 --integrator $i --out "$out/peers_T300_$i.csv"
      done ;;
    disagreement)
      # Fraction of grid points where a double-precision integrator's verdict differs from the reference.
      {
        echo "integrator,T,points,verdict_disagreements,fraction,escape_time_relative_error_max"
        for i in taylor-double dopri5 rkf78; do
          paste -d, <(tail -n +2 "$out/fig15a_T300.csv" | cut -d, -f5,6,11) <(tail -n +2 "$out/peers_T300_$i.csv" | cut -d, -f5,6) |
            awk -F, -v name=$i '
              { n++; if ($1 != $4) d++;
                else if ($1 == "true") { e = ($5 - $2) / $2; if (e < 0) e = -e; if (e > worst) worst = e } }
              END { printf "%s,300,%d,%d,%.4f,%.3g\n", name, n, d, d / n, worst }'
        done
      } > "$out/integrator_disagreement.csv" ;;
    *) echo "unknown stage $stage" >&2; exit 2 ;;
  esac
done
