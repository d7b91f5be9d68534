"""evaluate: every element faithful, checked against `eval` at 40 digits with exact decimals
(Python's decimal module, no MPFR), over the whole domain of each function."""
import concurrent.futures
import decimal
import math

import numpy as np
import pytest
import qwell
import support

rng = np.random.default_rng(2026)


def sample(param, n):
    """Points over the whole domain of a parameter: several decades, the edges, tiny values."""
    u = rng.uniform(0, 1, n)
    if param == "xi":  # 0 <= xi <= 1, densely near 0 and 1
        x = np.concatenate([u[: n // 2], 10.0 ** rng.uniform(-300, 0, n - n // 2)])
        x[:2] = [0.0, 1.0]
        return x
    if param == "Omega":
        return 10.0 ** rng.uniform(-3, 3, n)
    if param == "f":
        x = 10.0 ** rng.uniform(-12, 1.5, n)
        x[0] = 0.0
        x[1] = 1e-300  # a tiny root
        return x
    if param == "nu":
        return rng.uniform(-10, 10, n)
    if param == "k":
        return np.floor(10.0 ** rng.uniform(0, 5, n))
    raise AssertionError(param)


def assert_faithful_against_eval(name, args, values, status):
    for i in range(len(values)):
        point = [decimal.Decimal(float(a[i])) for a in args]  # the exact binary value
        expr = f"{name}({', '.join(str(p) for p in point)})" if args else name
        if status[i] == qwell.OUTSIDE_DOMAIN:
            with pytest.raises(ValueError):
                qwell.eval(expr, 40)
            continue
        reference = qwell.eval(expr, 40)
        assert status[i] == qwell.FAITHFUL, (expr, status[i], reference)
        lo, hi = support.enclosure(reference)
        if not support.is_faithful(values[i], lo, hi):
            lo, hi = support.enclosure(qwell.eval(expr, 120))  # 40 digits may not decide it
        assert support.is_faithful(values[i], lo, hi), (expr, values[i], reference)


FUNCTIONS = [s for s in qwell.names() if s["params"]]


@pytest.mark.parametrize("spec", FUNCTIONS, ids=[s["signature"].replace(" ", "") for s in FUNCTIONS])
def test_faithful_over_the_domain(spec):
    n = 12 if "k" in spec["params"] else 24
    args = [sample(p, n) for p in spec["params"]]
    values, status = qwell.evaluate(spec["name"], *args, return_status=True)
    assert values.shape == (n,) and values.dtype == np.float64
    assert_faithful_against_eval(spec["name"], args, values, status)


def test_xi_tilde_near_the_double_root_and_tiny_roots():
    Omega = np.array([1.184, 1.0, 0.8, 1.3, 0.5])
    f_s = qwell.evaluate("f_s", Omega)
    # f within a few ulps of f_s on both sides (the double root of Eq. (28)), and tiny f.
    f = np.concatenate([f_s, np.nextafter(f_s, 0), np.nextafter(f_s, 1), f_s * (1 - 1e-12), [1e-200, 5e-324]])
    W = np.concatenate([Omega, Omega, Omega, Omega, [1.0, 2.0]])
    values, status = qwell.evaluate("xi_tilde", W, f, return_status=True)
    assert_faithful_against_eval("xi_tilde", [W, f], values, status)


def test_constants_and_broadcasting():
    assert qwell.evaluate("beta").shape == () and isinstance(qwell.evaluate("beta"), np.float64)
    assert support.is_faithful(float(qwell.evaluate("beta")), *support.enclosure(qwell.constant("beta", 40)))
    grid = qwell.evaluate("xi_tilde", np.linspace(0.5, 2.5, 7)[:, None], np.linspace(0.01, 1.5, 5)[None, :])
    assert grid.shape == (7, 5)
    assert grid[3, 2] == qwell.evaluate("xi_tilde", np.linspace(0.5, 2.5, 7)[3], np.linspace(0.01, 1.5, 5)[2])


def test_decimal_strings_are_exact_decimals():
    values = qwell.evaluate("xi_tilde", ["1.184", "1.3"], "0.25")
    for v, w in zip(values, ["1.184", "1.3"]):
        assert support.is_faithful(v, *support.enclosure(qwell.eval(f"xi_tilde({w}, 0.25)", 40)))
    # 0.1 as a string is 1/10; as a double it is 0.1000000000000000055511151231257827...
    assert qwell.evaluate("f_s", "0.1") == qwell.evaluate("f_s", ["0.1"])[0]


def test_status_says_why():
    values, status = qwell.evaluate("xi_tilde", [1.0, -1.0, np.nan, 1.0], [0.2, 0.2, 0.2, np.inf], return_status=True)
    assert list(status) == [qwell.FAITHFUL, qwell.OUTSIDE_DOMAIN, qwell.NOT_FINITE, qwell.NOT_FINITE]
    assert not math.isnan(values[0]) and np.isnan(values[1:]).all()
    values, status = qwell.evaluate("C", [1e10000 if False else 1e300], 0.5, 1.0, 0.25, return_status=True)
    assert status[0] in (qwell.FAITHFUL, qwell.NOT_CERTIFIED)
    assert (status[0] == qwell.NOT_CERTIFIED) == bool(np.isnan(values[0]))


def test_threads_give_the_same_doubles():
    Omega, f = rng.uniform(0.5, 2.5, 20_000), rng.uniform(0.01, 1.5, 20_000)
    one = qwell.evaluate("xi_tilde", Omega, f)
    assert np.array_equal(one, qwell.evaluate("xi_tilde", Omega, f, threads=4), equal_nan=True)


def test_several_python_threads_at_once():
    Omega, f = rng.uniform(0.5, 2.5, 4000), rng.uniform(0.01, 1.5, 4000)
    names = ["xi_tilde", "f_esc", "f_s", "f_m0"]
    expected = [qwell.evaluate(n, Omega, f) if n == "xi_tilde" else qwell.evaluate(n, Omega) for n in names]
    with concurrent.futures.ThreadPoolExecutor(max_workers=4) as pool:
        futures = [pool.submit(lambda n: qwell.evaluate(n, Omega, f, threads=2) if n == "xi_tilde"
                               else qwell.evaluate(n, Omega, threads=2), n) for n in names * 3]
        for k, fut in enumerate(futures):
            assert np.array_equal(fut.result(), expected[k % 4], equal_nan=True)


def test_bad_input_messages():
    with pytest.raises(ValueError, match="unknown name 'xi_tild'; closest: xi_tilde"):
        qwell.evaluate("xi_tild", [1.0], [0.2])
    with pytest.raises(ValueError, match=r"f_m0 takes f_m0\(Omega\) or f_m0\(Omega, xi\); got 3 arguments"):
        qwell.evaluate("f_m0", [1.0], [0.2], [0.3])
    with pytest.raises(ValueError, match=r"expected a decimal such as 0.25, got 'abc'"):
        qwell.evaluate("f_s", ["abc"])
    with pytest.raises(ValueError, match="all as decimal strings"):
        qwell.evaluate("xi_tilde", [1.0], ["0.2"])
    with pytest.raises(ValueError, match="threads"):
        qwell.evaluate("f_s", [1.0], threads=0)
    with pytest.raises(ValueError, match="integers beyond 2"):
        qwell.evaluate("f_s", np.array([2**53 + 1], dtype=np.int64))


EDGES = [-1.0, -0.0, 0.0, 5e-324, 0.5, 1.0, 1.0000000000000002, 2.5, 100000.0, 100000.5, 100001.0]


@pytest.mark.parametrize("spec", FUNCTIONS, ids=[s["signature"].replace(" ", "") for s in FUNCTIONS])
def test_domain_edges_are_the_command_lines(spec):
    """OUTSIDE_DOMAIN exactly where eval (the catalogue's validate on exact decimals) refuses."""
    n = len(spec["params"])
    points = np.array(np.meshgrid(*[EDGES] * n)).reshape(n, -1) if n <= 2 else \
        np.array([rng.choice(EDGES, 40) for _ in range(n)])
    _, status = qwell.evaluate(spec["name"], *points, return_status=True)
    for i in range(points.shape[1]):
        expr = f"{spec['name']}({', '.join(str(decimal.Decimal(x)) for x in points[:, i])})"
        try:
            qwell.eval(expr, 5)
            refused = False
        except ValueError:
            refused = True
        assert refused == (status[i] == qwell.OUTSIDE_DOMAIN), expr


def test_decimal_points_beside_the_double_root_and_tiny():
    """Exact decimals the CLI certifies: f within 1e-60 of f_s (nearly a double root of Eq. (28))
    and f = 1e-1000 (a tiny root); faithful against eval at 40 digits."""
    f_s = decimal.Decimal(qwell.eval("f_s(1.184)", 90).value)
    fs = [str(f_s + decimal.Decimal("1e-60")), str(f_s - decimal.Decimal("1e-60")), "1e-1000", "3e-500"]
    values, status = qwell.evaluate("xi_tilde", "1.184", fs, return_status=True)
    assert (status == qwell.FAITHFUL).all(), status
    for v, f in zip(values, fs):
        assert support.is_faithful(v, *support.enclosure(qwell.eval(f"xi_tilde(1.184, {f})", 40))), f
