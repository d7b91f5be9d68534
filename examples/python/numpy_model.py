#!/usr/bin/env python3
"""A small numpy model of the truncated quartic well (Farid): xi_tilde (Eq. (28)) and the
escape envelope f_esc (Sec. 5), vectorized in float64 -- an estimate, the kind of
implementation test_numpy_model.py keeps honest with `import qwell`.

    import numpy_model
    numpy_model.xi_tilde(numpy.array([1.184, 1.3]), 0.25)
"""
import numpy as np


def _agm(a, b):
    for _ in range(64):
        a, b = (a + b) / 2, np.sqrt(a * b)
    return a


def complete_k(m):
    """K(m) for a parameter m < 1, by the arithmetic-geometric mean."""
    return np.pi / (2 * _agm(1.0, np.sqrt(1.0 - m)))


ETA = np.exp(-np.pi / 2)
BETA = 4 * complete_k(0.5) / (3 * np.pi)                          # Eq. (12)
ALPHA = 2 * np.pi * ETA / (complete_k(-1.0) * (1 + ETA * ETA))    # Eq. (16)
OMEGA_HAT = 3 / (2 * BETA)                                        # Eq. (21)


def f_s(Omega):
    return 8 * BETA**3 * np.asarray(Omega, dtype=float)**3 / (27 * ALPHA)   # Eq. (22)


def f_m0(Omega):
    return 2 / ALPHA * (1 - BETA * np.asarray(Omega, dtype=float))          # Eq. (29)


def f_esc(Omega):
    """The envelope: max(f_m0, f_s) up to Omega_hat, f_mpi = -f_m0 beyond (Sec. 5)."""
    Omega = np.asarray(Omega, dtype=float)
    return np.where(Omega > OMEGA_HAT, -f_m0(Omega), np.maximum(f_m0(Omega), f_s(Omega)))


def xi_tilde(Omega, f):
    """Eq. (28) in s = xi^(1/4): s^3 - beta Omega s^2 + (alpha/2) f = 0 below f_s (MMpi, the
    root in (0, 2 beta Omega / 3)), s^3 - beta Omega s^2 - (alpha/2) f = 0 from f_s on (MM0,
    the one real root); xi = s^4 clipped at 1 (escape). Closed-form cubic roots."""
    Omega, f = np.broadcast_arrays(np.asarray(Omega, dtype=float), np.asarray(f, dtype=float))
    b, c = BETA * Omega, ALPHA * f / 2
    p = -b * b / 3                     # s = t + b/3: t^3 + p t + q = 0
    below = f < f_s(Omega)
    with np.errstate(invalid="ignore", divide="ignore"):
        # MMpi: three real roots, the middle one (trigonometric form).
        q = c - 2 * b**3 / 27
        r = 2 * np.sqrt(-p / 3)
        angle = np.arccos(np.clip(3 * q / (p * r), -1, 1)) / 3
        s_pi = r * np.cos(angle - 2 * np.pi / 3) + b / 3
        # MM0: one real root (Cardano).
        q0 = -c - 2 * b**3 / 27
        d = np.sqrt(q0 * q0 / 4 + p**3 / 27)
        s_0 = np.cbrt(-q0 / 2 + d) + np.cbrt(-q0 / 2 - d) + b / 3
    s = np.where(below, s_pi, s_0)
    return np.where(f == 0, 0.0, np.minimum(s**4, 1.0))
