#!/usr/bin/env python3
"""An independent double-precision model of the truncated quartic well
(Farid), using only Python's standard library -- the kind of implementation a
maintainer regression-tests with `qwell check`.

    python3 quartic_well.py rows     > values.csv   # expr,value rows
    python3 quartic_well.py envelope > envelope.csv # the layout of tables/envelope.csv
    python3 quartic_well.py grid 100000 > grid.csv  # xi_tilde on an (Omega, f) grid
    qwell check values.csv --digits 12
"""
import math
import sys


def agm(a, b):
    for _ in range(64):
        a, b = (a + b) / 2, math.sqrt(a * b)
        if a == b:
            break
    return a


def complete_k(m):
    """K(m) for parameter m < 1, by the arithmetic-geometric mean."""
    return math.pi / (2 * agm(1.0, math.sqrt(1.0 - m)))


K_INV_SQRT2 = complete_k(0.5)
K_I = complete_k(-1.0)
ETA = math.exp(-math.pi / 2)
BETA = 4 * K_INV_SQRT2 / (3 * math.pi)                    # Eq. (12)
ALPHA = 2 * math.pi * ETA / (K_I * (1 + ETA * ETA))       # Eq. (16)
OMEGA_HAT = 3 / (2 * BETA)                                # Eq. (21)


def xi_s(w):
    return (2 * BETA * w / 3) ** 4                        # Eq. (20)


def f_s(w):
    return 8 * BETA ** 3 * w ** 3 / (27 * ALPHA)          # Eq. (22)


def f_m0(w, xi=1.0):
    return 2 / ALPHA * (xi ** 0.75 - BETA * w * xi ** 0.5)   # Eq. (25)


def f_mpi(w, xi=1.0):
    return -f_m0(w, xi)                                   # Eq. (27)


def f_esc(w):
    """The envelope built from where each mechanism exists (Sec. 5)."""
    if w > OMEGA_HAT:
        return f_mpi(w), "MMpi"
    m0, s = f_m0(w), f_s(w)
    return (m0, "MM0") if m0 > s else (s, "SM")


def xi_tilde(w, f):
    """Eq. (28) in s = xi^(1/4), solved by bisection in double precision."""
    if f == 0:
        return 0.0, "none"
    b, c = BETA * w, ALPHA * f / 2
    s_c = 2 * b / 3
    if f < f_s(w):                       # the smaller root of s^3 - b s^2 + c, below s_c
        g, lo, hi, branch = (lambda s: s * s * (s - b) + c), 0.0, s_c, "MMpi"
    else:                                # the one root of s^3 - b s^2 - c, above s_c
        g, lo, hi, branch = (lambda s: s * s * (s - b) - c), s_c, s_c + c ** (1 / 3) + 1, "MM0"
    glo = g(lo)
    for _ in range(200):
        mid = (lo + hi) / 2
        if (g(mid) > 0) == (glo > 0):
            lo = mid
        else:
            hi = mid
    s = (lo + hi) / 2
    return min(s ** 4, 1.0), branch


def rows():
    print("expr,value")
    print(f"K_inv_sqrt2,{K_INV_SQRT2!r}")
    print(f"K_i,{K_I!r}")
    print(f"eta,{ETA!r}")
    print(f"beta,{BETA!r}")
    print(f"alpha,{ALPHA!r}")
    print(f"Omega_hat,{OMEGA_HAT!r}")
    print(f"f_hat,{1 / ALPHA!r}")
    for w in ("0.8", "1.0", "1.184", "1.5", "2.2"):
        x = float(w)
        print(f'"xi_s({w})",{xi_s(x)!r}')
        print(f'"f_s({w})",{f_s(x)!r}')
        print(f'"f_esc({w})",{f_esc(x)[0]!r}')
    for w, f in (("1.184", "0.25"), ("1.0", "0.2"), ("0.8", "0.3"), ("1.4", "0.35")):
        print(f'"xi_tilde({w}, {f})",{xi_tilde(float(w), float(f))[0]!r}')


def envelope():
    print("Omega,f_m0,f_m0_radius,f_s,f_s_radius,f_mpi,f_mpi_radius,f_esc,f_esc_radius,mechanism")
    for i in range(50, 251):
        w = i / 100
        esc, mechanism = f_esc(w)
        print(f"{i // 100}.{i % 100:02d},{f_m0(w)!r},0,{f_s(w)!r},0,{f_mpi(w)!r},0,{esc!r},0,{mechanism}")


def grid(n):
    """n rows of xi_tilde on an (Omega, f) grid over [0.1, 2.5] x [0, 1.2]."""
    print("expr,value")
    side = int(n ** 0.5) + 1
    count = 0
    for i in range(side):
        for j in range(side):
            if count == n:
                return
            w, f = f"{0.1 + 2.4 * i / side:.6f}", f"{1.2 * j / side:.6f}"
            print(f'"xi_tilde({w}, {f})",{xi_tilde(float(w), float(f))[0]!r}')
            count += 1


if __name__ == "__main__":
    mode = sys.argv[1] if len(sys.argv) > 1 else "rows"
    if mode == "grid":
        grid(int(sys.argv[2]))
    else:
        {"rows": rows, "envelope": envelope}[mode]()
