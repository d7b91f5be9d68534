#!/usr/bin/env bash
# The constant table against its baselines, whole process, output discarded,
# best of REPEATS runs (default 3; at least 10 below 10^5 digits) of each:
#   bare MPFR        pi plus one AGM (build/bench/baseline_pi_agm)
#   Arb, one route   the ten constants as Arb balls, correctly rounded (bench/arb_constants.c)
#   Arb, all routes  the same with every route qwell runs, checked for overlap
#   qwell all        `qwell constants --format json` (every certified route, cross-checked), 1 thread
#   qwell all -t2    the same with --threads 2
#   qwell primary    `--routes primary` (one certified route per constant)
# Ratios: qwell all / Arb all, qwell all -t2 / Arb all, qwell primary / Arb one.
# The Arb program is compiled here from Debian libflint-arb-dev (installed on
# demand if missing); it is not a dependency of qwell.
# Usage: bench/constants_vs_baseline.sh [BUILD_DIR] [DIGITS...]   (default 1000 10000 100000; add 1000000 when wanted)
set -euo pipefail
build="${1:-build}"
shift || true
digits=("$@")
[ ${#digits[@]} -gt 0 ] || digits=(1000 10000 100000)
repeats="${REPEATS:-3}"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

if [ ! -f /usr/include/arb.h ]; then
  echo "installing libflint-arb-dev for the Arb comparison (bench only)" >&2
  apt-get install -y libflint-arb-dev libflint-dev >&2
fi
arb="$build/bench-arb/arb_constants"
mkdir -p "$build/bench-arb"
if [ ! -x "$arb" ] || [ "$here/bench/arb_constants.c" -nt "$arb" ]; then
  cc -O2 -o "$arb" "$here/bench/arb_constants.c" -I/usr/include/flint -lflint-arb -lflint -lmpfr -lgmp -lm
fi
[ -x "$build/bench/baseline_pi_agm" ] || cmake --build "$build" --target baseline_pi_agm >&2

best() {  # best wall seconds of $runs runs; fails if the command fails
  python3 - "$runs" "$@" <<'PY'
import subprocess, sys, time
n = int(sys.argv[1]); cmd = sys.argv[2:]
best = None
for _ in range(n):
    s = time.perf_counter()
    subprocess.run(cmd, stdout=subprocess.DEVNULL, check=True)
    t = time.perf_counter() - s
    best = t if best is None else min(best, t)
print(f"{best:.3f}")
PY
}

echo "load: $(uptime | sed 's/.*load average/load average/'), $(nproc) cores, best of $repeats (at least 10 below 10^5 digits)"
printf "| %-8s | %9s | %9s | %9s | %9s | %11s | %9s | %12s | %15s | %17s |\n" digits "bare MPFR" "Arb one" "Arb all" \
  "qwell all" "qwell all t2" "qwell primary" "all/Arb all" "all t2/Arb all" "primary/Arb one"
printf "|%s|\n" "----------|-----------|-----------|-----------|-----------|-------------|-----------|--------------|-----------------|-------------------"
for n in "${digits[@]}"; do
  # Below 10^5 digits a run is mostly start-up (20-70 ms): best of 10 at least,
  # or one scheduling hiccup on the shared machine decides the ratio.
  runs=$repeats
  if [ "$n" -lt 100000 ] && [ "$runs" -lt 10 ]; then runs=10; fi
  b=$(best "$build/bench/baseline_pi_agm" "$n")
  a1=$(best "$arb" "$n" one)
  aa=$(best "$arb" "$n" all)
  qa=$(best "$build/qwell" constants --digits "$n" --format json)
  q2=$(best "$build/qwell" constants --digits "$n" --format json --threads 2)
  qp=$(best "$build/qwell" constants --digits "$n" --format json --routes primary)
  ratios=$(python3 -c "print(f'{$qa/$aa:.2f} {$q2/$aa:.2f} {$qp/$a1:.2f}')")
  read -r r1 r2 r3 <<<"$ratios"
  printf "| %-8s | %7s s | %7s s | %7s s | %7s s | %9s s | %11s s | %12s | %15s | %17s |\n" "$n" "$b" "$a1" "$aa" "$qa" "$q2" "$qp" "$r1" "$r2" "$r3"
done
# Same digits from both: the Arb program prints value and radius per constant.
n="${digits[0]}"
"$arb" "$n" all | awk '{print $1, $2}' > "$work/arb.txt"
"$build/qwell" constants --digits "$n" --format csv | tail -n +2 | cut -d, -f1,5 | tr ',' ' ' > "$work/qwell.txt"
python3 - "$work/arb.txt" "$work/qwell.txt" "$n" <<'PY'
import sys
from decimal import Decimal
arb = {l.split()[0]: Decimal(l.split()[1]) for l in open(sys.argv[1])}
qw = {l.split()[0]: Decimal(l.split()[1]) for l in open(sys.argv[2])}
same = all(arb[k] == qw[k] for k in qw)
print(f"at {sys.argv[3]} digits Arb and qwell print {'the same' if same else 'DIFFERENT'} values for all {len(qw)} constants")
PY
