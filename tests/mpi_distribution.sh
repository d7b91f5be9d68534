#!/usr/bin/env bash
# The MPI backend of distribute_chunks, on one machine: tests/mpi_distribution_probe
# under `mpirun --oversubscribe` against the threaded run. Usage: mpi_distribution.sh SCENARIO PROBE
# Scenarios: bytes_identical worker_throws manager_throws manager_exits_early rank_killed.
# Every mpirun is bounded by `timeout`: a hang fails the test (exit 124).
set -uo pipefail
scenario=$1 probe=$2
. "$(dirname "${BASH_SOURCE[0]}")/mpi_test_env.sh"
ranks() { local n=$1; shift; timeout 90 mpirun -n "$n" --oversubscribe "$probe" "$@"; }

case $scenario in
  bytes_identical)
    "$probe" --threads 1 --rounds 2 --out "$work/threads1" 2> "$work/threads1.err" || fail "threads 1 exit $?"
    grep -q '"backend":"threads"' "$work/threads1.err" || fail "no threads backend without mpirun"
    "$probe" --threads 2 --rounds 2 --out "$work/threads2" 2> "$work/threads2.err" || fail "threads 2 exit $?"
    cmp "$work/threads1" "$work/threads2" || fail "1 vs 2 threads differ"
    [ "$(wc -l < "$work/threads1")" -gt 1000 ] || fail "probe output too short"
    for setup in "2 1" "3 1" "2 2"; do
      set -- $setup
      ranks "$1" --threads "$2" --rounds 2 --out "$work/mpi$1x$2" 2> "$work/mpi$1x$2.err" || fail "mpirun -n $1 --threads $2 exit $?"
      grep -q "\"backend\":\"mpi\",\"manager\":true,\"ranks\":$1" "$work/mpi$1x$2.err" || fail "-n $1: not the mpi backend"
      cmp "$work/threads1" "$work/mpi$1x$2" || fail "mpirun -n $1 --threads $2 differs from the threaded run"
    done
    ;;
  worker_throws)
    ranks 2 --threads 1 --fail-on-worker --out "$work/out" 2> "$work/run.err"; status=$?
    [ $status -ne 0 ] && [ $status -ne 124 ] || fail "exit $status (want non-zero, no hang)"
    grep -q "on rank 1: probe failure on a worker" "$work/run.err" || fail "no message naming the rank and the failure"
    ;;
  manager_throws)
    ranks 3 --threads 1 --fail-chunk 7 --out "$work/out" 2> "$work/run.err"; status=$?
    [ $status -ne 0 ] && [ $status -ne 124 ] || fail "exit $status (want non-zero, no hang)"
    grep -q "probe failure at chunk 7" "$work/run.err" || fail "no message naming the chunk"
    ;;
  manager_exits_early)
    ranks 3 --threads 1 --manager-exits-early --out "$work/out" 2> "$work/run.err"; status=$?
    [ $status -eq 2 ] || fail "exit $status (want the manager's 2, no hang)"
    ;;
  rank_killed)
    ranks 2 --threads 1 --kill-worker-at 100 --out "$work/out" 2> "$work/run.err"; status=$?
    [ $status -ne 0 ] && [ $status -ne 124 ] || fail "exit $status (want non-zero, no hang)"
    [ ! -e "$work/out" ] || fail "output written by a job that lost a rank"
    ;;
  *) echo "unknown scenario $scenario" >&2; exit 2 ;;
esac
echo "ok ($scenario)"
