#!/usr/bin/env bash
# Rows checked per second by `qwell check` on a 10^5-row file of xi_tilde
# values from the Python example model (double precision), at --digits 12
# (DIGITS=... for others), beside two baselines in the same run: the Python
# model producing that file, and `qwell check --no-first-pass` (every row by
# the full certified path, as before the first pass; the output is the same,
# which the script checks). Wall and CPU seconds (the machine is shared).
# Usage: bench/check_throughput.sh [BUILD_DIR] [ROWS]
set -euo pipefail
build="${1:-build}" rows="${2:-100000}" digits="${DIGITS:-12}"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
bstart=$(date +%s.%N)
python3 "$here/examples/python/quartic_well.py" grid "$rows" > "$work/grid.csv"
bend=$(date +%s.%N)
run() {  # $1: output name, rest: extra options; writes wall, CPU (user+sys), RSS
  local out="$1"; shift
  local start end
  start=$(date +%s.%N)
  /usr/bin/time -f "%U %S %M" -o "$work/$out.time" "$build/qwell" check "$work/grid.csv" --digits "$digits" "$@" \
    > "$work/$out.txt" || true
  end=$(date +%s.%N)
  echo "$start $end $(tail -n 1 "$work/$out.time")" > "$work/$out.stats"
}
run first
run full --no-first-pass
cmp -s "$work/first.txt" "$work/full.txt" && same=yes || same=NO
python3 - "$rows" "$bstart" "$bend" "$work/first.stats" "$work/full.stats" "$same" "$(tail -n 1 "$work/first.txt")" <<'PY'
import sys
rows = int(sys.argv[1]); bs, be = map(float, sys.argv[2:4])
def stats(path):
    s, e, u, k, rss = open(path).read().split()
    return float(e) - float(s), float(u) + float(k), int(rss)
t, c, rss = stats(sys.argv[4]); t0, c0, rss0 = stats(sys.argv[5])
b = be - bs
print(f"qwell check: {rows} rows in {t:.2f} s = {rows / t:.0f} rows/s wall, {c:.2f} s CPU = {rows / c:.0f} rows/s CPU, peak RSS {rss / 1024:.0f} MiB")
print(f"  {sys.argv[7]}")
print(f"--no-first-pass: {t0:.2f} s = {rows / t0:.0f} rows/s wall, {c0:.2f} s CPU = {rows / c0:.0f} rows/s CPU, "
      f"peak RSS {rss0 / 1024:.0f} MiB; first pass speed-up {c0 / c:.1f}x CPU; output identical: {sys.argv[6]}")
print(f"baseline (the Python model writing the rows): {b:.2f} s = {rows / b:.0f} rows/s; check/baseline time ratio {t / b:.2f}")
PY
