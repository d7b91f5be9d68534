#!/usr/bin/env bash
# One trajectory's cost at equal accuracy: qwell's taylor-double (an estimate,
# double precision) and its reference mode (converged) against scipy's
# solve_ivp (DOP853 and Radau, events on |q| = 1) on the early escapes of
# bench_dynamics.cpp; then bench_dynamics itself (the integrator alone, the
# reference mode to T = 2000) and the scan's scaling from 1 to 2 threads.
#   bench/dynamics_vs_scipy.sh BUILD_DIR
# Equal accuracy: every run's t_escape is compared with the converged reference
# run's (15 significant digits printed, 24 agreeing); a run's digits are
# -log10 |t - t_ref| / t_ref, the fewest over the points. Each scipy method is
# timed at every tolerance rtol = atol = 1e-6 .. 1e-14 and the ratio quoted at the
# loosest tolerance whose digits reach taylor-double's (tighter ones are not run). CPU seconds (process
# time) in one Python process, qwell through its Python module (build/python):
# both pay their own Python-side overhead, scipy's right-hand side is Python.
#
# scipy: Debian's python3-scipy cannot be installed beside Boost 1.81 (it pulls
# libboost-dev 1.74 through python3-pythran), so when /usr/bin/python3 has no
# scipy the script fetches the Debian archives with `apt-get download` into a
# cache folder ($XDG_CACHE_HOME/qwell/scipy-debian, else BUILD_DIR/scipy-debian)
# and unpacks them there with `dpkg -x`, used through PYTHONPATH and
# LD_LIBRARY_PATH; the system's packages are left alone. Without the archive
# (offline) the scipy half is skipped with a message.
set -euo pipefail
build=$(cd "${1:-build}" && pwd)
python=/usr/bin/python3
echo "load average $(cut -d' ' -f1-3 /proc/loadavg), $(nproc) cores"

scipy_ok=1
if ! "$python" -c 'import scipy.integrate' 2> /dev/null; then
  root=${XDG_CACHE_HOME:+$XDG_CACHE_HOME/qwell/scipy-debian}
  root=${root:-$build/scipy-debian}
  if [ ! -e "$root/unpacked" ]; then
    mkdir -p "$root/archives"
    if (cd "$root/archives" && apt-get download python3-scipy python3-numpy python3-decorator libgfortran5 \
          libquadmath0 libblas3 liblapack3 liblbfgsb0 > download.log 2>&1); then
      for deb in "$root"/archives/*.deb; do dpkg -x "$deb" "$root"; done
      touch "$root/unpacked"
    else
      echo "scipy: apt-get download failed (archive unreachable?), see $root/archives/download.log; skipping scipy" >&2
      scipy_ok=0
    fi
  fi
  if [ "$scipy_ok" = 1 ]; then
    lib=$root/usr/lib/x86_64-linux-gnu
    export PYTHONPATH=$root/usr/lib/python3/dist-packages${PYTHONPATH:+:$PYTHONPATH}
    export LD_LIBRARY_PATH=$lib:$lib/blas:$lib/lapack${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
    "$python" -c 'import scipy.integrate' || { echo "scipy: the unpacked copy in $root does not import; skipping scipy" >&2; scipy_ok=0; }
  fi
fi

if [ "$scipy_ok" = 1 ]; then
  PYTHONPATH=$build/python${PYTHONPATH:+:$PYTHONPATH} "$python" - <<'PY'
import math, time
import numpy, scipy
from scipy.integrate import solve_ivp
import qwell

points = [("1.1", "0.225"), ("1.184", "0.22"), ("1.184", "0.25")]  # early escapes (bench_dynamics.cpp)
T = 500

def cpu_per_call(run, seconds=1.0, least=3):
    """CPU seconds per call of run() (process time), repeated for about `seconds`."""
    run()
    n, start = 0, time.process_time()
    while n < least or time.process_time() - start < seconds:
        run()
        n += 1
    return (time.process_time() - start) / n

def scipy_escape(method, tolerance, W, f):
    W, f = float(W), float(f)
    rhs = lambda t, x: [x[1], -4 * x[0] ** 3 + f * math.cos(W * t)]
    up = lambda t, x: x[0] - 1
    down = lambda t, x: x[0] + 1
    up.terminal = down.terminal = True
    s = solve_ivp(rhs, (0, T), [0.0, 0.0], method=method, rtol=tolerance, atol=tolerance, events=[up, down])
    t = [e[0] for e in s.t_events if len(e)]
    return min(t) if t else None

reference = {p: qwell.escape(*p, T=T) for p in points}
truth = {p: float(reference[p].t_escape.value) for p in points}
def digits(values):
    """Fewest correct significant digits over the points (capped at 14: the reference prints 15)."""
    worst = 14.0
    for p, t in values.items():
        if t is None:
            return 0.0
        error = abs(t - truth[p]) / truth[p]
        worst = min(worst, max(0.0, -math.log10(error)) if error > 0 else 14.0)  # 0: another crossing found
    return worst

print(f"scipy {scipy.__version__} ({scipy.__file__}), numpy {numpy.__version__}")
print("t_escape, converged reference: " + ", ".join(f"({W}, {f}) {reference[(W, f)].t_escape.value} "
      f"({reference[(W, f)].t_escape.digits} digits agree)" for W, f in points))
rows = []
def measure(name, one):
    values = {p: one(*p) for p in points}
    per = cpu_per_call(lambda: [one(*p) for p in points]) / len(points)
    rows.append((name, digits(values), per))
    each = " ".join(f"{digits({p: values[p]}):4.1f}" for p in points)
    print(f"{name:28s} {digits(values):5.1f} digits ({each})  {per * 1e6:10.0f} us CPU per trajectory")
    return rows[-1]

print("integrator                   digits: fewest (each point)        CPU per trajectory")
q_double = measure("qwell taylor-double", lambda W, f: qwell.escape(W, f, T=T, integrator="taylor-double").t_escape)
q_reference = measure("qwell reference (converged)", lambda W, f: float(qwell.escape(W, f, T=T).t_escape.value))
best = {}
for method in ("DOP853", "Radau"):
    for exponent in range(6, 15):
        tolerance = 10.0 ** -exponent
        name, d, per = measure(f"scipy {method} tol 1e-{exponent}", lambda W, f: scipy_escape(method, tolerance, W, f))
        if d >= q_double[1]:  # reached: tighter tolerances only cost more (Radau's grow to seconds)
            best[method] = (exponent, d, per)
            break
agree = min(reference[p].t_escape.digits for p in points)
for method in ("DOP853", "Radau"):
    reached = [r for r in rows if r[0].startswith(f"scipy {method}")]
    top = max(reached, key=lambda r: r[1])
    if method in best:
        exponent, d, per = best[method]
        print(f"equal accuracy: scipy {method} needs tol 1e-{exponent} for taylor-double's {q_double[1]:.1f} digits "
              f"({d:.1f}): {per / q_double[2]:.1f}x taylor-double's CPU; the reference ({agree} digits agree, "
              f"beyond double) costs {q_reference[2] / per:.2f}x that scipy run")
    else:
        print(f"equal accuracy: scipy {method} never reaches taylor-double's {q_double[1]:.1f} digits (best "
              f"{top[1]:.1f} at {top[0].split()[-1]}, {top[2] / q_double[2]:.1f}x taylor-double's CPU; the reference "
              f"costs {q_reference[2] / top[2]:.2f}x that scipy run)")
PY
fi
"$build/bench/bench_dynamics" --benchmark_filter=taylor_double
"$build/bench/bench_dynamics" --benchmark_filter=reference
for threads in 1 2; do
  /usr/bin/time -f "escape-scan 27 points T=300, $threads thread(s): %e s wall, %U s user" \
    "$build/qwell" escape-scan --quiet --Omega 1.10:1.18:3 --f 0.20:0.24:9 --T 300 --threads $threads > /dev/null
done
