#!/usr/bin/env python3
"""qwell.evaluate("xi_tilde", ...) at 10^6 random points over Omega in [0.5, 2.5], f in [0.01, 1.5],
one thread: points per second, every element's status, and the same loop through a plain numpy
float64 implementation of Eq. (28) (examples/python/numpy_model.py; not certified) as the ratio.

    PYTHONPATH=build/python python3 bench/python_evaluate.py [POINTS] [REPEATS]
"""
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "examples", "python"))
import numpy_model  # noqa: E402
import qwell  # noqa: E402


def best_of(repeats, run):
    """The best wall time and the best CPU time of this process (one thread: CPU time is the
    time on one core, which a loaded machine does not inflate)."""
    wall, cpu = [], []
    for _ in range(repeats):
        start, start_cpu = time.perf_counter(), time.process_time()
        result = run()
        wall.append(time.perf_counter() - start)
        cpu.append(time.process_time() - start_cpu)
    return (min(wall), min(cpu)), result


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 10**6
    repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    rng = np.random.default_rng(20)
    Omega, f = rng.uniform(0.5, 2.5, n), rng.uniform(0.01, 1.5, n)
    certified_time, (values, status) = best_of(repeats, lambda: qwell.evaluate("xi_tilde", Omega, f, return_status=True))
    numpy_time, plain = best_of(repeats, lambda: numpy_model.xi_tilde(Omega, f))
    counts = np.bincount(status, minlength=len(qwell.STATUS))
    print(f"points                  {n}")
    for label, (wall, cpu) in (("qwell.evaluate", certified_time), ("numpy Eq. (28)", numpy_time)):
        print(f"{label:<23} wall {wall:.3f} s = {n / wall:,.0f} points/s, CPU {cpu:.3f} s = {n / cpu:,.0f} points/s")
    print(f"ratio                   {certified_time[0] / numpy_time[0]:.1f}x numpy's wall time, "
          f"{certified_time[1] / numpy_time[1]:.1f}x its CPU time (one thread, best of {repeats}; "
          "numpy not certified)")
    print("status                  " + ", ".join(f"{name} {c}" for name, c in zip(qwell.STATUS, counts)))
    far = np.abs(f / numpy_model.f_s(Omega) - 1) > 1e-3
    print(f"numpy's largest relative error (f not within 0.1% of f_s): {np.max(np.abs(plain[far] / values[far] - 1)):.1e}")
    return 0 if counts[qwell.FAITHFUL] == n else 1


if __name__ == "__main__":
    sys.exit(main())
