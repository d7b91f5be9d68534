#!/usr/bin/env bash
# Regenerates tables/simulation/ (expensive: reference runs to T = 2000; run
# on a quiet machine, ~1 h on 2 cores). Usage: scripts/simulation-tables.sh QWELL_BINARY [OUT_DIR] [STAGE...]
# Stages: histories escapes grid300 grid1000 grid2000 response peers disagreement robustness grid300sin
# grid1000sin response_robustness averaged (default: all). The last five are the robustness sets of issue 24 (tables/simulation/README.md).
set -euo pipefail
# Exit code 1 from a scan means some points are unresolved: a result, kept in the table.
run() { "$@" || [ $? -eq 1 ]; }
qwell=${1:?usage: simulation-tables.sh QWELL_BINARY [OUT_DIR] [STAGE...]}
out=${2:-tables/simulation}
shift $(( $# >= 2 ? 2 : 1 ))
stages=${*:-histories escapes grid300 grid1000 grid2000 response peers disagreement robustness grid300sin grid1000sin response_robustness averaged}
# The robustness samples of Figs. 13-14 (tables/simulation/README.md, "Robustness sets"): the box the printed digits allow, both ends
# and the middle, in Omega and f, under both forcing conventions.
box_fig13=(--Omega 1.1145:1.1155:3 --f 0.2185:0.2195:3)
box_fig14=(--Omega 1.1835:1.1845:3 --f 0.245:0.255:3)
# First-beat histories (every 0.05) of the robustness samples that escape within T_early; rows: Omega f phase t_escape.
early_histories() {
  tail -n +2 "$out/fig13_fig14_robustness.csv" | awk -F, '$5 == "true" && $6 < 80 { print $1, $2, $4, $6 }' |
    while read -r Omega f phase t; do
      T=$(awk -v t="$t" 'BEGIN { printf "%.2f", t + 0.05 }')
      n=$(awk -v T="$T" 'BEGIN { printf "%d", T / 0.05 + 1.5 }')
      "$qwell" simulate --Omega "$Omega" --f "$f" --phase "$phase" --T "$T" --samples "$n" > "$out/robustness_history_${Omega}_${f}_${phase}.csv"
    done
}
# Per response row, the first-beat maximum of H0 with its first-order fast part removed (qwell simulate's
# H0_averaged column over [0, first_beat_end]); rows of the response table FILE, forcing convention PHASE.
averaged_rows() {  # response-file phase
  echo "Omega,f,phase,first_beat_end,first_beat_max_averaged_energy,escaped_in_first_beat"
  tail -n +2 "$1" | while IFS=, read -r Omega f beat _; do
    T=$(awk -v t="$beat" 'BEGIN { printf "%.3f", int(t * 1000 + 0.999999) / 1000 }')
    "$qwell" simulate --Omega "$Omega" --f "$f" --phase "$2" --T "$T" --samples 2001 |
      awk -F, -v O="$Omega" -v f="$f" -v ph="$2" -v b="$beat" '
        /^# / { esc = ($0 ~ /escaped=true/) ? "true" : "false" }
        /^[0-9]/ { if ($1 + 0 <= b + 0 && (m == "" || $7 + 0 > m + 0)) m = $7 }
        END { printf "%s,%s,%s,%s,%s,%s\n", O, f, ph, b, m, esc }'
  done
}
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
    robustness)
      { "$qwell" escape-scan --quiet "${box_fig13[@]}" --T 300 --phase cos
        for args in "${box_fig13[*]} --T 300 --phase sin" "${box_fig14[*]} --T 300 --phase cos" "${box_fig14[*]} --T 300 --phase sin" \
                    "--Omega 1.115:1.115:1 --f 0.219:0.219:1 --T 2000 --phase sin" "--Omega 1.184:1.184:1 --f 0.25:0.25:1 --T 2000 --phase sin"; do
          # shellcheck disable=SC2086
          "$qwell" escape-scan --quiet $args | tail -n +2
        done
      } > "$out/fig13_fig14_robustness.csv.tmp" && mv "$out/fig13_fig14_robustness.csv.tmp" "$out/fig13_fig14_robustness.csv"
      early_histories ;;
    grid300sin)
      # The T = 300 grid's lines within 0.02 of Omega* under the sin forcing of Eq. (4).
      run "$qwell" escape-scan --quiet --Omega 1.12:1.15:4 --f 0.18:0.26:17 --T 300 --phase sin --out "$out/fig15a_T300_sin.csv" --summary "$out/fig15a_T300_sin_summary.csv" ;;
    grid1000sin)
      # The T = 1000 grid's lines within 0.02 of Omega* under the sin forcing (sec7-terminal-time's second horizon).
      run "$qwell" escape-scan --quiet --Omega 1.12:1.14:2 --f 0.18:0.26:9 --T 1000 --phase sin --out "$out/fig15a_T1000_sin.csv" --summary "$out/fig15a_T1000_sin_summary.csv" ;;
    response_robustness)
      # Fig. 15(b) under the sin forcing, and at the ends of the printed amplitudes' boxes under cos.
      for f in 0.1 0.25 0.5; do run "$qwell" response --f $f --phase sin --Omega 0.5:1.5:21 --out "$out/fig15b_response_f${f}_sin.csv"; done
      for f in 0.05 0.15 0.245 0.255 0.45 0.55; do run "$qwell" response --f $f --Omega 0.5:1.5:21 --out "$out/fig15b_response_f$f.csv"; done ;;
    averaged)
      for f in 0.1 0.25 0.5; do
        averaged_rows "$out/fig15b_response_f$f.csv" cos > "$out/fig15b_averaged_f$f.csv.tmp" && mv "$out/fig15b_averaged_f$f.csv.tmp" "$out/fig15b_averaged_f$f.csv"
        averaged_rows "$out/fig15b_response_f${f}_sin.csv" sin > "$out/fig15b_averaged_f${f}_sin.csv.tmp" && mv "$out/fig15b_averaged_f${f}_sin.csv.tmp" "$out/fig15b_averaged_f${f}_sin.csv"
      done
      for f in 0.05 0.15 0.245 0.255 0.45 0.55; do
        averaged_rows "$out/fig15b_response_f$f.csv" cos > "$out/fig15b_averaged_f$f.csv.tmp" && mv "$out/fig15b_averaged_f$f.csv.tmp" "$out/fig15b_averaged_f$f.csv"
      done ;;
    averaged_one)
      # One response file and phase (tests/simulation_subset.sh): simulation-tables.sh QWELL OUT averaged_one FILE PHASE.
      averaged_rows "$2" "$3"; exit 0 ;;
    *) echo "unknown stage $stage" >&2; exit 2 ;;
  esac
done
