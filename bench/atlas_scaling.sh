#!/usr/bin/env bash
# The atlas's work distribution: cost per point class, scaling 1 -> 2 threads and
# 1 -> 2 ranks, and the manager's overhead per chunk against a point's cost.
#   bench/atlas_scaling.sh BUILD_MPI [CLASSES]
# BUILD_MPI: the MPI executables of a -DQWELL_MPI=ON build (build/mpi: qwell, tests/mpi_distribution_probe).
# CLASSES (default "early no-escape-300"; add late-2000 for a converged T = 2000
# run, ~1 min): each is one grid point run alone on one thread (escape-scan),
# CPU seconds (user + sys) and wall. The probe runs twice: chunks of ~3-25 ms
# (ITERATIONS, default 300000) and chunks 100x cheaper (ITERATIONS / 100), where
# a manager that cannot keep up would show as a lost speed-up. `qwell atlas` runs
# on ATLAS_GRID (default 40 points to T = 300, mixed classes) and on CHEAP_GRID
# (180 early escapes, 36 columns), 1 x 1 thread, 1 x 2 threads and mpirun -n 2 x 1 thread,
# interleaved (REPEATS rounds, best of them), the output folders compared.
# State the machine's load (printed) with any figure: 2 shared cores here.
set -euo pipefail
build=$(cd "${1:?usage: atlas_scaling.sh BUILD_MPI [CLASSES]}" && pwd)
classes=${2:-early no-escape-300}
qwell=$build/qwell probe=$build/tests/mpi_distribution_probe
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl_vader_single_copy_mechanism=none
now() { date +%s.%N; }
repeats=${REPEATS:-3}  # 1 -> 2 rank comparisons: best of this many, alternating (the load varies)
best() { python3 -c "import sys; print(min(map(float, sys.argv[1:])))" "$@"; }
echo "load: $(cut -d' ' -f1-3 /proc/loadavg), $(nproc) cores"

# 1. Points per second per core, per class (one point, one thread, whole process).
median_point=""
for class in $classes; do
  case $class in
    early) point=(--Omega 1.1:1.1:1 --f 0.26:0.26:1 --T 300) ;;          # escapes near t = 14
    no-escape-300) point=(--Omega 1.1:1.1:1 --f 0.18:0.18:1 --T 300) ;;  # bounded to T = 300
    late-2000) point=(--Omega 1.16:1.16:1 --f 0.19:0.19:1 --T 2000) ;;   # escapes near t = 845
    *) echo "unknown class $class" >&2; exit 2 ;;
  esac
  cost=$(python3 - "$qwell" escape-scan --quiet --threads 1 "${point[@]}" <<'PY'
import os, subprocess, sys, time
start = time.perf_counter()
child = subprocess.Popen(sys.argv[1:], stdout=subprocess.DEVNULL)
_, status, usage = os.wait4(child.pid, 0)
if os.waitstatus_to_exitcode(status) not in (0, 1):
    sys.exit("escape-scan failed")
print(usage.ru_utime + usage.ru_stime, time.perf_counter() - start)
PY
)
  read -r cpu wall <<< "$cost"
  python3 -c "c, w = $cpu, $wall; print(f'class {\"$class\":14s} {c:8.3f} s CPU/point ({w:.3f} s wall)  {1/c:8.3f} points/s/core  (${point[*]})')"
  [ -z "$median_point" ] && median_point=$cpu
done

# 2. Scaling 1 -> 2 ranks: the probe's chunks of uneven cost (one in 25 is 1000x
# the lightest: 10 heavy chunks in 200, so the heaviest do not bound the speed-up;
# ITERATIONS=300000 makes a light chunk ~3-25 ms and a heavy one ~3 s here), one
# compute thread per rank; rank 0 also runs the manager thread.
probe_scaling() {  # ITERATIONS: 1 rank against mpirun -n 2, best of the repeats, the manager's report
  local iterations=$1 chunks=${CHUNKS:-200} ones=() twos=() t0 t1 t2 report
  report="${TMPDIR:-/tmp}/atlas_scaling.$$"
  for _ in $(seq "$repeats"); do
    t0=$(now); "$probe" --threads 1 --chunks "$chunks" --iterations "$iterations" --out /dev/null 2> /dev/null; t1=$(now)
    mpirun -n 2 --bind-to none "$probe" --threads 1 --chunks "$chunks" --iterations "$iterations" --report --out /dev/null \
      2> "$report"
    t2=$(now)
    ones+=("$(python3 -c "print($t1-$t0)")") twos+=("$(python3 -c "print($t2-$t1)")")
  done
  python3 - "$iterations" "$(best "${ones[@]}")" "$(best "${twos[@]}")" "$report" "$median_point" <<'PY'
import json, sys
iterations = sys.argv[1]
one, two = map(float, sys.argv[2:4])
reports = [json.loads(l) for l in open(sys.argv[4]) if l.startswith("{")]
manager = next(r for r in reports if r["manager"])
worker = next(r for r in reports if not r["manager"])
print(f"probe --iterations {iterations}, best of repeats: 1 rank x 1 thread: {one:.3f} s; mpirun -n 2 x 1 thread: {two:.3f} s "
      f"(whole processes); speed-up {one / two:.2f}, efficiency {one / (2 * two):.2f}; inside distribute_chunks "
      f"{manager['wall_seconds']:.3f} s")
chunks = manager["chunks"]
per_message = manager["manager_message_seconds"] / max(manager["manager_messages"], 1)
idle = manager["manager_overhead_seconds"] - manager["manager_message_seconds"]
round_trip = worker["wait_seconds"] / max(worker["chunks"], 1)
print(f"  manager thread CPU {manager['manager_overhead_seconds'] * 1e3:.1f} ms in all for {chunks} chunks: "
      f"{per_message * 1e6:.1f} us per message ({manager['manager_messages']} messages), idle polls "
      f"{idle * 1e3:.1f} ms = {100 * idle / manager['wall_seconds']:.2f} % of one core; mean chunk "
      f"{1e3 * one / chunks:.2f} ms")
print(f"  worker round trip per chunk {round_trip * 1e6:.1f} us wall ({worker['chunks']} chunks on rank 1)")
if sys.argv[5]:
    median = float(sys.argv[5])
    print(f"  against the first class's point ({median:.3f} s CPU): manager {100 * per_message / median:.4f} % per chunk, "
          f"worker round trip {100 * round_trip / median:.4f} % per chunk (an atlas chunk holds a column of points)")
PY
  rm -f "$report"
}
iterations=${ITERATIONS:-300000}
probe_scaling "$iterations"
probe_scaling $((iterations / 100))

# 3. qwell atlas itself: 1 x 1 thread, 1 x 2 threads, mpirun -n 2 x 1 thread, interleaved (one chunk
# per Omega column), the three folders compared byte for byte.
atlas_scaling() {  # label grid...
  local label=$1 scratch ones=() twos=() mpis=() t0 t1 t2 t3 same
  shift
  scratch=$(mktemp -d)
  for _ in $(seq "$repeats"); do
    rm -rf "$scratch/one" "$scratch/threads" "$scratch/ranks"
    t0=$(now); "$qwell" atlas "$@" --threads 1 --quiet --out "$scratch/one" || [ $? -eq 1 ]; t1=$(now)
    "$qwell" atlas "$@" --threads 2 --quiet --out "$scratch/threads" || [ $? -eq 1 ]; t2=$(now)
    mpirun -n 2 --bind-to none "$qwell" atlas "$@" --threads 1 --quiet --out "$scratch/ranks" || [ $? -eq 1 ]; t3=$(now)
    ones+=("$(python3 -c "print($t1-$t0)")") twos+=("$(python3 -c "print($t2-$t1)")") mpis+=("$(python3 -c "print($t3-$t2)")")
  done
  same=$(diff -r "$scratch/one" "$scratch/threads" > /dev/null && diff -r "$scratch/one" "$scratch/ranks" > /dev/null &&
         echo "byte-identical" || echo "DIFFERENT")
  python3 -c "one=$(best "${ones[@]}"); two=$(best "${twos[@]}"); mpi=$(best "${mpis[@]}")
print(f'atlas $label, best of $repeats ($*): 1 x 1 thread {one:.2f} s; 1 x 2 threads {two:.2f} s: speed-up {one/two:.2f}, efficiency {one/(2*two):.2f}; mpirun -n 2 x 1 thread {mpi:.2f} s: speed-up {one/mpi:.2f}, efficiency {one/(2*mpi):.2f}; outputs $same')"
  rm -rf "$scratch"
}
read -r -a atlas_grid <<< "${ATLAS_GRID:---Omega 1.1:1.17:8 --f 0.18:0.26:5 --T 300}"
read -r -a cheap_grid <<< "${CHEAP_GRID:---Omega 1.10:1.17:36 --f 0.27:0.31:5 --T 300}"
atlas_scaling "mixed" "${atlas_grid[@]}"
atlas_scaling "early escapes" "${cheap_grid[@]}"
echo "load: $(cut -d' ' -f1-3 /proc/loadavg) (at the end)"
