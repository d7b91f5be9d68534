#!/usr/bin/env bash
# scipy's solve_ivp (DOP853 and RK45, at its default tolerances rtol 1e-3,
# atol 1e-6 and at tight ones, 1e-12) at Fig. 13 (Omega 1.115, f 0.219) and
# Fig. 14 (Omega 1.184, f 0.25), each trajectory piped into
# `qwell check-trajectory -`. Prints, per run, the digits right at t = 100,
# 500, 1000 and the escape verdict.
#
# usage: examples/scipy_trajectory.sh QWELL [T]   (T: horizon, default 100;
#        the example in docs/check.md used 2000)
#
# On Debian 12 python3-scipy cannot be installed beside Boost 1.81 (it pulls
# libboost1.74-dev through pythran), so scipy comes from a private unpack of
# Debian's own packages (apt-get download + dpkg -x, nothing installed). When
# scipy cannot be had that way either, the example is skipped with its reason.
set -euo pipefail
qwell=${1:?usage: scipy_trajectory.sh QWELL [T]}
T=${2:-100}
here=$(cd "$(dirname "$0")" && pwd)
if ! python3 -c 'import scipy' 2>/dev/null; then
  unpack=${QWELL_SCIPY_UNPACK:-${XDG_CACHE_HOME:-$HOME/.cache}/qwell-scipy}
  if [ ! -d "$unpack/usr/lib/python3/dist-packages/scipy" ]; then
    mkdir -p "$unpack/debs"
    if ! (cd "$unpack/debs" && apt-get download python3-scipy python3-numpy python3-decorator libgfortran5 \
            libquadmath0 libblas3 liblapack3 liblbfgsb0 >/dev/null 2>&1); then
      echo "skipped: scipy is not installed and apt-get download of python3-scipy and its libraries failed (no network or no Debian archive)"
      exit 0
    fi
    for deb in "$unpack"/debs/*.deb; do dpkg -x "$deb" "$unpack"; done
  fi
  export PYTHONPATH="$unpack/usr/lib/python3/dist-packages${PYTHONPATH:+:$PYTHONPATH}"
  lib="$unpack/usr/lib/$(dpkg-architecture -qDEB_HOST_MULTIARCH 2>/dev/null || echo x86_64-linux-gnu)"
  export LD_LIBRARY_PATH="$lib:$lib/blas:$lib/lapack${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
fi
if ! reason=$(python3 -c 'import scipy.integrate' 2>&1); then
  echo "skipped: scipy cannot be imported: ${reason##*$'\n'}"
  exit 0
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for point in "1.184 0.25 14" "1.115 0.219 13"; do
  set -- $point
  for method in DOP853 RK45; do
    for tol in default tight; do
      tols=""
      [ "$tol" = tight ] && tols="--rtol 1e-12 --atol 1e-12"
      name="Fig. $3 $method $tol"
      python3 "$here/python/scipy_trajectory.py" --Omega "$1" --f "$2" --T "$T" --every 10 --method "$method" $tols \
        > "$work/run.csv"
      status=0
      "$qwell" check-trajectory - --Omega "$1" --f "$2" --format json < "$work/run.csv" > "$work/report.json" \
        2> "$work/err.txt" || status=$?
      if [ "$status" -gt 2 ]; then
        echo "$name: qwell check-trajectory failed (exit $status): $(cat "$work/err.txt")" >&2
        exit 1
      fi
      python3 - "$name" "$status" "$work/report.json" "$work/err.txt" <<'PY'
import json, sys
name, status, report, err = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4]
j = json.load(open(report))
digits = {int(float(s["t"])): s["correct_digits"] for s in j["samples"]}
at = ", ".join(f"t={t}: {digits[t]}" if t in digits else f"t={t}: -" for t in (100, 500, 1000))
e = j.get("escape")
verdict = (e["verdict"] + ": " + e["message"]) if e else ("stopped: " + j.get("error", open(err).read().strip()))
print(f"{name} (exit {status}): digits right {at}; certified at {j['run']['certified_digits']} digits")
print(f"    escape {verdict}")
PY
    done
  done
done
