#!/usr/bin/env bash
# Rows checked per second by `qwell check` on a 10^5-row file of xi_tilde
# values from the Python example model (double precision), at --digits 12,
# beside a baseline in the same run: the Python model producing that file.
# Usage: bench/check_throughput.sh [BUILD_DIR] [ROWS]
set -euo pipefail
build="${1:-build}" rows="${2:-100000}"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
bstart=$(date +%s.%N)
python3 "$here/examples/python/quartic_well.py" grid "$rows" > "$work/grid.csv"
bend=$(date +%s.%N)
start=$(date +%s.%N)
/usr/bin/time -f "%M" -o "$work/rss" "$build/qwell" check "$work/grid.csv" --digits 12 > "$work/out.txt" || true
end=$(date +%s.%N)
python3 - "$rows" "$start" "$end" "$bstart" "$bend" "$(tail -n 1 "$work/rss")" "$(tail -n 1 "$work/out.txt")" <<'PY'
import sys
rows = int(sys.argv[1]); s, e, bs, be = map(float, sys.argv[2:6]); rss = int(sys.argv[6]); summary = sys.argv[7]
t, b = e - s, be - bs
print(f"qwell check: {rows} rows in {t:.2f} s = {rows / t:.0f} rows/s, peak RSS {rss / 1024:.0f} MiB")
print(f"  {summary}")
print(f"baseline (the Python model writing the rows): {b:.2f} s = {rows / b:.0f} rows/s; check/baseline time ratio {t / b:.2f}")
PY
