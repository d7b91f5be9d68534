#!/usr/bin/env bash
# Adversarial runs of qwell (issue 18): what a careless or hostile user types.
# Usage: scripts/adversarial.sh QWELL [BLOCK [N [SEED]]]
#   BLOCK numerics: a seeded sweep of N valid points (default 10000) over
#   [0.9, 1.3] x [0.1, 0.35] at short T, every integrator in turn: never exit
#   2 or 3, and the printed numbers never contradict the printed verdict.
# ctest runs a few hundred points of it (adversarial_numerics_sweep); this
# script, with the default N, is the long run. Exit status: 0 when every
# point passes, 1 otherwise (each failure printed with its command line).
set -uo pipefail
qwell=${1:?usage: adversarial.sh QWELL [BLOCK [N [SEED]]]}
block=${2:-all}
status=0

# ---------------------------------------------------------------------------
# Block numerics (owner: the numerics of escape, issue 18 items 2-5, 19).
# A 31-bit linear congruential generator in shell arithmetic: the same points
# on every machine (no awk or shuf whose generators differ between builds).
numerics_sweep() {
  local n=$1 seed=$2 x=$2 i Omega f T integrator out rc
  local integrators=(reference taylor-double dopri5 rkf78)
  next() { x=$(( (1103515245 * x + 12345) % 2147483648 )); }
  for (( i = 0; i < n; i++ )); do
    next; local o=$(( 9000 + x % 4001 ))   # Omega in units of 1e-4: 0.9000 .. 1.3000
    next; local a=$(( 1000 + x % 2501 ))   # f in units of 1e-4: 0.1000 .. 0.3500
    next; T=$(( 1 + x % 40 ))              # T: 1 .. 40
    Omega=$(printf '%d.%04d' $(( o / 10000 )) $(( o % 10000 )))
    f=$(printf '0.%04d' "$a")
    integrator=${integrators[$(( i % 4 ))]}
    out=$("$qwell" escape --Omega "$Omega" --f "$f" --T "$T" --integrator "$integrator" 2>&1)
    rc=$?
    local line="$qwell escape --Omega $Omega --f $f --T $T --integrator $integrator"
    if [ $rc -ne 0 ] && [ $rc -ne 1 ]; then
      echo "FAIL exit $rc: $line"; echo "$out" | tail -3; status=1; continue
    fi
    # The verdict and max |q| beside it: below 1 without an escape, 1 with one.
    local escaped q
    escaped=$(awk '$1 == "escaped" {print $2}' <<< "$out")
    q=$(awk '$1 == "max_abs_q" {print $2}' <<< "$out")
    if [ "$escaped" = false ] && ! awk -v q="$q" 'BEGIN { exit !(q + 0 < 1) }'; then
      echo "FAIL max_abs_q $q beside escaped false: $line"; status=1
    fi
    if [ "$escaped" = true ] && [ "$q" != 1 ]; then
      echo "FAIL max_abs_q $q beside escaped true: $line"; status=1
    fi
  done
}
if [ "$block" = all ] || [ "$block" = numerics ]; then
  numerics_sweep "${3:-10000}" "${4:-18}"
  [ $status -eq 0 ] && echo "numerics: ${3:-10000} points, none exited 2 or 3, none contradicted its verdict"
fi
# ---------------------------------------------------------------------------

exit $status
