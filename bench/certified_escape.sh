#!/usr/bin/env bash
# Certified escape verdicts (issue 13) and their cost against the reference run.
#   bench/certified_escape.sh QWELL tables   - writes tables/certified/fig13.json, fig14.json
#                                              (qwell escape --certify; Fig. 13 takes ~10 min on one core)
#   [T=1000] bench/certified_escape.sh QWELL fig15
#                                            - writes tables/certified/fig15_T$T.csv and its summary (T = 300 by
#                                              default): the Fig. 15(a) grid of tables/simulation at T = 300,
#                                              certified at horizon T, one Omega line per shard (T = 300 ~15 min
#                                              on one core, T = 1000 ~45 min); the shards concatenate to the
#                                              unsharded scan's bytes
#   bench/certified_escape.sh QWELL bench    - CPU seconds (user + sys, /usr/bin/time) of `qwell escape --certify`
#                                              against its reference pair (`qwell escape`, the P and 2P runs the
#                                              certified run also makes) per class: early escape (t ~ 28), no escape
#                                              to T = 300, Fig. 14 (t ~ 109), Fig. 13 (late escape, t ~ 1820); medians
#                                              of ROUNDS (default 5) interleaved rounds, Fig. 13 one round (its
#                                              certified run takes minutes; FIG13_ROUNDS to change), with the
#                                              ratio certified/reference (target <= 3), the median of the rounds' own
#                                              ratios (robust to a machine whose speed drifts), the certified part alone
#                                              (certified - reference) over the reference, and the load average
#                                              around each class. LONG=1 adds no escape to T = 2000 (minutes).
#   bench/certified_escape.sh QWELL quick    - the bench without Fig. 13
#   bench/certified_escape.sh QWELL digits   - digits against T: at fixed certified digits D, how long the
#                                              enclosure stays narrower than 1e-6 (enclosed_until), for
#                                              three points; no reference run (--integrator taylor-double)
set -euo pipefail
qwell=${1:?usage: certified_escape.sh path/to/qwell tables|fig15|bench|quick|digits}
mode=${2:-bench}
here=$(cd "$(dirname "$0")/.." && pwd)
out="$here/tables/certified"
cpu() {  # OUT command...: prints user + sys CPU seconds of the whole process (wait4's rusage), its output to OUT
  python3 - "$@" <<'PY'
import os, subprocess, sys
with open(sys.argv[1], "w") as out:
    child = subprocess.Popen(sys.argv[2:], stdout=out)
    _, status, usage = os.wait4(child.pid, 0)
code = os.waitstatus_to_exitcode(status)
if code not in (0, 1):
    sys.exit(f"failed ({code}): {' '.join(sys.argv[2:])}")
print(f"{usage.ru_utime + usage.ru_stime:.3f}")
PY
}
median() { python3 -c "import statistics, sys; print(statistics.median(map(float, sys.argv[1:])))" "$@"; }
timed() {  # class Omega f T rounds: interleaved rounds of the reference pair, then the same run with --certify
  local class=$1 rounds=$5 refs=() certs=() load0 load1 verdict r json
  shift
  json=$(mktemp)
  load0=$(cut -d' ' -f1 /proc/loadavg)
  for r in $(seq "$rounds"); do
    refs+=("$(cpu /dev/null "$qwell" escape --Omega "$1" --f "$2" --T "$3" --format json)")
    certs+=("$(cpu "$json" "$qwell" escape --Omega "$1" --f "$2" --T "$3" --certify --format json)")
  done
  load1=$(cut -d' ' -f1 /proc/loadavg)
  verdict=$(python3 -c "import json, sys; j = json.load(open(sys.argv[1]))
print(f\"reference {j['class']} at {j['digits_used']} digits, certified {j['certified_verdict']} at {j['certified_digits_used']}\")" "$json")
  rm -f "$json"
  python3 - "$class" "$1" "$2" "$3" "$rounds" "$load0" "$load1" "$verdict" \
    "$(median "${refs[@]}")" "$(median "${certs[@]}")" "${refs[*]}" "${certs[*]}" <<'PY'
import sys
cls, W, f, T, rounds, l0, l1, verdict = sys.argv[1:9]
import statistics
ref, cert = float(sys.argv[9]), float(sys.argv[10])
# Each round runs the two side by side: the median of the rounds' own ratios follows a machine whose
# speed drifts between rounds (a shared VM) better than the ratio of the two medians.
paired = statistics.median(c / r for r, c in zip(map(float, sys.argv[11].split()), map(float, sys.argv[12].split())))
print(f"{cls:18s} Omega={W} f={f} T={T}: reference {ref:7.2f} s, --certify {cert:7.2f} s CPU; "
      f"ratio {cert / ref:5.2f} ({'<=' if cert <= 3 * ref else 'ABOVE'} 3), per-round ratio {paired:5.2f}, "
      f"certified part {(cert - ref) / ref:5.2f}x; median of {rounds} round{'s' if rounds != '1' else ''}, load {l0} -> {l1}")
print(f"{'':18s} {verdict}; rounds (s): reference {sys.argv[11]}; --certify {sys.argv[12]}")
PY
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
    # The horizon: T=300 (default), 1000 or 2000 writes fig15_T$T.csv and its summary.
    T=${T:-300}
    for k in 1 2 3 4 5 6 7 8 9; do
      "$qwell" escape-scan --quiet --Omega 1.10:1.18:9 --f 0.18:0.26:17 --T "$T" --certify --threads 1 \
        --shard $k/9 --out "$tmp/rows_$k.csv" --summary "$tmp/summary_$k.csv" || [ $? -eq 1 ]
    done
    { cat "$tmp/rows_1.csv"; for k in 2 3 4 5 6 7 8 9; do tail -n +2 "$tmp/rows_$k.csv"; done; } > "$out/fig15_T$T.csv.tmp"
    { cat "$tmp/summary_1.csv"; for k in 2 3 4 5 6 7 8 9; do tail -n +2 "$tmp/summary_$k.csv"; done; } > "$out/fig15_T${T}_summary.csv.tmp"
    mv "$out/fig15_T$T.csv.tmp" "$out/fig15_T$T.csv"
    mv "$out/fig15_T${T}_summary.csv.tmp" "$out/fig15_T${T}_summary.csv"
    rm -rf "$tmp"
    ;;
  bench|quick)
    rounds=${ROUNDS:-5}
    echo "$(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg); CPU = user + sys of the whole process"
    timed "early escape" 1.1 0.225 40 "$rounds"        # t ~ 28
    timed "no escape T=300" 1.184 0.19 300 "$rounds"
    timed "Fig. 14" 1.184 0.25 2000 "$rounds"           # escape at t ~ 109
    if [ "$mode" = bench ]; then
      timed "Fig. 13" 1.115 0.219 2000 "${FIG13_ROUNDS:-1}"  # late escape, t ~ 1820 (minutes)
      [ -z "${LONG:-}" ] || timed "no escape T=2000" 1.1 0.23 2000 "${FIG13_ROUNDS:-1}"  # (minutes)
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
