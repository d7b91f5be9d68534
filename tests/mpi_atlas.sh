#!/usr/bin/env bash
# `qwell atlas` under mpirun (-DQWELL_MPI=ON build) against the same binary's
# threaded run (without mpirun it never starts MPI: the default binary's path).
#   mpi_atlas.sh bytes_identical QWELL   mpirun -n 2 and -n 3 write the same folder, byte for byte
#   mpi_atlas.sh rank_killed QWELL       SIGKILL to rank 1 mid-run: the job ends non-zero, no hang;
#                                        --resume under threads completes it, byte-identical
#   mpi_atlas.sh refused QWELL           a folder the manager refuses (exit 2): the waiting workers are released
set -uo pipefail
scenario=$1 qwell=$2
. "$(dirname "${BASH_SOURCE[0]}")/mpi_test_env.sh"

case $scenario in
  bytes_identical)
    # Every layer: escape columns, first beat, a 2-sample phase ensemble, one line.
    grid=(--Omega 1.1:1.18:3 --f 0.2:0.26:3 --T 30,60 --ensemble 2 --ensemble-T 30 --lines 1.15 --line-levels 2 --line-T 30 --quiet)
    "$qwell" atlas "${grid[@]}" --threads 2 --out "$work/threads" 2> "$work/threads.err" || fail "threaded run exit $?"
    for n in 2 3; do
      timeout 120 mpirun -n $n --oversubscribe "$qwell" atlas "${grid[@]}" --threads 1 --out "$work/mpi$n" 2> "$work/mpi$n.err" ||
        fail "mpirun -n $n exit $?"
      diff -r "$work/threads" "$work/mpi$n" > "$work/diff$n.err" || fail "mpirun -n $n wrote different bytes"
    done
    [ "$(ls "$work/threads/chunks" | wc -l)" -ge 10 ] || fail "too few chunks to exercise the queue"
    ;;
  rank_killed)
    grid=(--Omega 1.1:1.18:6 --f 0.2:0.26:3 --T 40,80 --quiet)
    "$qwell" atlas "${grid[@]}" --threads 2 --out "$work/reference" 2> "$work/reference.err" || fail "reference run exit $?"
    total=$(ls "$work/reference/chunks" | wc -l)
    timeout 120 mpirun -n 2 --oversubscribe "$qwell" atlas "${grid[@]}" --threads 1 --out "$work/killed" 2> "$work/killed.err" &
    job=$!
    # Rank 1 is the process whose environment says so and whose command line names this folder.
    victim=""
    for _ in $(seq 600); do
      for p in $(pgrep -f -- "--out $work/killed"); do
        tr '\0' '\n' < /proc/$p/environ 2> /dev/null | grep -qx OMPI_COMM_WORLD_RANK=1 && victim=$p
      done
      [ -n "$victim" ] && [ "$(ls "$work/killed/chunks" 2> /dev/null | wc -l)" -ge 1 ] && break
      sleep 0.1
    done
    [ -n "$victim" ] || fail "rank 1 not found"
    kill -KILL "$victim"
    wait $job; status=$?
    [ $status -ne 0 ] && [ $status -ne 124 ] || fail "job exit $status after losing rank 1 (want non-zero, no hang)"
    before=$(ls "$work/killed/chunks" | wc -l)
    [ "$before" -lt "$total" ] || fail "the job finished before rank 1 was killed ($before of $total chunks)"
    [ ! -e "$work/killed/escape.csv" ] || fail "a layer CSV written by a job that lost a rank"
    "$qwell" atlas "${grid[@]}" --threads 2 --out "$work/killed" --resume 2> "$work/resume.err" || fail "--resume exit $?"
    diff -r "$work/reference" "$work/killed" > "$work/diff.err" || fail "resumed folder differs from the uninterrupted run"
    echo "killed rank 1 with $before of $total chunks committed; resumed"
    ;;
  refused)
    mkdir -p "$work/busy" && echo x > "$work/busy/something"
    timeout 60 mpirun -n 3 --oversubscribe "$qwell" atlas --Omega 1.1:1.18:2 --f 0.2:0.26:2 --T 30 --threads 1 \
      --out "$work/busy" 2> "$work/refused.err"; status=$?
    [ $status -eq 2 ] || fail "exit $status (want the manager's 2, no hang)"
    grep -q -- "--out" "$work/refused.err" || fail "the refusal does not name --out"
    ;;
  *) echo "unknown scenario $scenario" >&2; exit 2 ;;
esac
echo "ok ($scenario)"
