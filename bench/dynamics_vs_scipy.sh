#!/usr/bin/env bash
# Per-trajectory cost on one core: qwell's taylor-double against scipy's DOP853
# (rtol = atol = 1e-12, events on |q| = 1 on its dense output) on the early
# escapes, where both are accurate; the reference mode to T = 2000; and the
# scan's scaling from 1 to 2 threads. Usage: bench/dynamics_vs_scipy.sh BUILD_DIR
set -euo pipefail
build=${1:-build}
# On Debian 12, python3-scipy depends on python3-pythran -> libboost-dev (1.74), which conflicts with
# libboost1.81-dev: then the scipy half is skipped with a message.
if ! python3 -c 'import scipy' 2>/dev/null; then
  apt-get install -y python3-scipy || echo "python3-scipy cannot be installed here (see above); skipping scipy" >&2
fi
python3 -c 'import scipy' 2>/dev/null && python3 - <<'PY'
import time, math
from scipy.integrate import solve_ivp
points = [(1.1, 0.225), (1.184, 0.22), (1.184, 0.25)]
def run(W, f):
    rhs = lambda t, x: [x[1], -4 * x[0]**3 + f * math.cos(W * t)]
    up = lambda t, x: x[0] - 1; up.terminal = True
    down = lambda t, x: x[0] + 1; down.terminal = True
    return solve_ivp(rhs, (0, 500), [0.0, 0.0], method="DOP853", rtol=1e-12, atol=1e-12, events=[up, down], dense_output=True)
start = time.perf_counter(); n = 0
while time.perf_counter() - start < 5:
    for W, f in points:
        s = run(W, f); n += 1
per = (time.perf_counter() - start) / n
for W, f in points:
    s = run(W, f)
    t = [e[0] for e in s.t_events if len(e)]
    print(f"scipy DOP853 ({W}, {f}): escape at {min(t) if t else None}")
print(f"scipy DOP853 per trajectory: {per * 1e6:.0f} us")
PY
"$build/bench/bench_dynamics" --benchmark_filter=taylor_double
"$build/bench/bench_dynamics" --benchmark_filter=reference
for threads in 1 2; do
  /usr/bin/time -f "escape-scan 27 points T=300, $threads thread(s): %e s" \
    "$build/qwell" escape-scan --quiet --Omega 1.10:1.18:3 --f 0.20:0.24:9 --T 300 --threads $threads > /dev/null
done
