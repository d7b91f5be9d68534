#!/usr/bin/env bash
# check-trajectory's cost: 10^4 samples over T = 300 at Fig. 13's point
# (Omega 1.115, f 0.219) against one `escape --certify` to T = 300 at the same
# digits (issue 21: at most 1.5x). The samples come from `qwell simulate` at
# double precision (an estimate; only the cost matters here). CPU seconds by
# /usr/bin/time, best of 3 each. Usage: bench/check_trajectory.sh BUILD_DIR
set -euo pipefail
build=${1:-build}
qwell="$build/qwell"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$qwell" simulate --Omega 1.115 --f 0.219 --T 300 --samples 10000 --digits 16 | grep -v '^#' | cut -d, -f1-3 \
  > "$work/samples.csv"
digits=$("$qwell" check-trajectory "$work/samples.csv" --Omega 1.115 --f 0.219 --format json |
  python3 -c 'import json,sys; print(json.load(sys.stdin)["run"]["certified_digits"])' || true)
echo "samples: $(($(wc -l < "$work/samples.csv") - 1)), certified digits (auto): $digits"
best() {  # best CPU time (user + sys) of 3 runs of "$@"
  local b=""
  for _ in 1 2 3; do
    /usr/bin/time -f "%U %S" -o "$work/time" "$@" > /dev/null || true
    local t
    t=$(tail -n 1 "$work/time" | awk '{print $1 + $2}')
    if [ -z "$b" ] || awk "BEGIN{exit !($t < $b)}"; then b=$t; fi
  done
  echo "$b"
}
check=$(best "$qwell" check-trajectory "$work/samples.csv" --Omega 1.115 --f 0.219 --certify-digits "$digits")
escape=$(best "$qwell" escape --Omega 1.115 --f 0.219 --T 300 --certify --certify-digits "$digits")
echo "check-trajectory, 10^4 samples, T = 300: ${check} s CPU"
echo "escape --certify, T = 300:               ${escape} s CPU (includes its reference run)"
awk "BEGIN{printf \"ratio: %.2f\n\", $check / $escape}"
