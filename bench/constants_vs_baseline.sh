#!/usr/bin/env bash
# Times `qwell constants --digits N` against the bare-MPFR baseline (pi plus
# one AGM) in the same run, and reports the ratio and peak memory.
# Usage: bench/constants_vs_baseline.sh [BUILD_DIR] [DIGITS...]
set -euo pipefail
build="${1:-build}"
shift || true
digits=("$@")
[ ${#digits[@]} -gt 0 ] || digits=(100000 1000000)
measure() {  # prints "seconds peak_kb"
  /usr/bin/time -f "%e %M" -o /tmp/qwell-bench-time.$$ "$@" > /dev/null
  cat /tmp/qwell-bench-time.$$
}
printf "%-9s %12s %12s %8s %14s %14s\n" digits baseline_s qwell_s ratio baseline_kB qwell_kB
for n in "${digits[@]}"; do
  read -r bt bm < <(measure "$build/bench/baseline_pi_agm" "$n")
  read -r qt qm < <(measure "$build/qwell" constants --digits "$n" --format json)
  ratio=$(python3 -c "print(f'{$qt/$bt:.2f}')")
  printf "%-9s %12s %12s %8s %14s %14s\n" "$n" "$bt" "$qt" "$ratio" "$bm" "$qm"
done
rm -f /tmp/qwell-bench-time.$$
