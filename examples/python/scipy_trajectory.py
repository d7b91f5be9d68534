#!/usr/bin/env python3
"""Eq. (2), q'' + 4 q^3 = f cos(Omega t), from rest with scipy's solve_ivp,
written for `qwell check-trajectory -`: CSV t,q,p at the sample times, then
the escape record (escape,T at the first |q| = 1 found by solve_ivp's event
location, or escape,none). Sample times are whole multiples of --every,
printed as exact decimals; q and p as Python prints doubles (the shortest
decimal that reads back to the same double).

usage: scipy_trajectory.py --Omega 1.115 --f 0.219 --T 2000 --every 10
                           --method DOP853 [--rtol 1e-3 --atol 1e-6]
"""
import argparse
import math
import sys

from scipy.integrate import solve_ivp


def main():
    a = argparse.ArgumentParser()
    a.add_argument("--Omega", type=float, required=True)
    a.add_argument("--f", type=float, required=True)
    a.add_argument("--T", type=int, required=True)
    a.add_argument("--every", type=int, default=10)
    a.add_argument("--method", default="DOP853")
    a.add_argument("--rtol", type=float, default=1e-3)  # solve_ivp's defaults
    a.add_argument("--atol", type=float, default=1e-6)
    o = a.parse_args()
    W, f = o.Omega, o.f

    def rhs(t, x):
        return [x[1], -4 * x[0] ** 3 + f * math.cos(W * t)]

    def up(t, x):
        return x[0] - 1

    def down(t, x):
        return x[0] + 1

    up.terminal = down.terminal = True
    times = list(range(0, o.T + 1, o.every))
    s = solve_ivp(rhs, (0, o.T), [0.0, 0.0], method=o.method, rtol=o.rtol, atol=o.atol,
                  events=[up, down], t_eval=times)
    out = sys.stdout
    out.write("t,q,p\n")
    for k in range(len(s.t)):
        out.write(f"{times[k]},{repr(float(s.y[0][k]))},{repr(float(s.y[1][k]))}\n")
    hits = [e[0] for e in s.t_events if len(e)]
    out.write(f"escape,{repr(float(min(hits)))}\n" if hits else "escape,none\n")


if __name__ == "__main__":
    main()
