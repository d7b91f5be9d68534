"""qwell: the certified model of the truncated quartic well, from Python.

M. Farid, *Escape dynamics of a particle from a purely-nonlinear truncated quartic
potential well under harmonic excitation*: q'' + 4 q^3 = f cos(Omega t), |q| < 1.
Three grades of number, always labelled: Certified (an enclosure proved to contain the
true value), Converged (a reference computation that agrees with itself at a higher
precision) and estimates (plain floats).

    >>> import qwell
    >>> print(qwell.constant("beta", 20))
    >>> qwell.evaluate("xi_tilde", [1.184, 1.3], 0.25)      # faithful doubles

Errors: unusable input raises ValueError with the command line's message; NOT CERTIFIED
is a status (Certified.certified is False, evaluate's status array), never an exception;
an internal error raises RuntimeError. docs/python.md has the whole interface.
"""

import concurrent.futures as _futures
import json as _json
import numbers as _numbers

import numpy as _np

from . import _qwell
from ._qwell import Certified, Converged, EscapeResult, constant, names

__version__ = _qwell.__version__

__all__ = ["Certified", "Converged", "EscapeResult", "CheckReport", "constant", "eval", "names", "evaluate",
           "escape", "escape_scan", "check", "FAITHFUL", "NOT_CERTIFIED", "OUTSIDE_DOMAIN", "NOT_FINITE", "STATUS"]

# The status codes of evaluate(..., return_status=True).
FAITHFUL = 0        #: proved one of the two doubles bracketing the true value
NOT_CERTIFIED = 1   #: the precision budget did not decide it (the value is NaN)
OUTSIDE_DOMAIN = 2  #: an argument outside the function's domain (NaN); qwell.eval gives the message
NOT_FINITE = 3      #: an argument is NaN or infinite (NaN)
STATUS = ("faithful", "not certified", "outside the domain", "argument not finite")


def eval(expr, digits=30):  # noqa: A001 - the name of `qwell eval`
    """One certified value, as `qwell eval EXPR --digits D`.

    expr: a call with exact decimal arguments, such as "xi_tilde(1.184, 0.25)" or "beta"
    (qwell.names() lists them). Returns a Certified: .value (correctly rounded to `digits`
    significant digits), .radius, .digits, .certified, .reason, .mechanism; float(x) is the
    nearest double. Raises ValueError for an unknown name or an argument outside the domain.

    >>> qwell.eval("f_s(1.184)", 20).value
    """
    return _qwell.eval(expr, digits)


def _is_text(a):
    return isinstance(a, (str, bytes)) or (isinstance(a, _np.ndarray) and a.dtype.kind in "USO") or (
        isinstance(a, (list, tuple)) and len(a) > 0 and all(isinstance(x, str) for x in _np.ravel(_np.asarray(a, dtype=object))))


def _as_binary(a, position):
    x = _np.asarray(a)
    if x.dtype.kind == "b" or x.dtype.kind not in "iuf":
        raise ValueError(f"argument {position}: expected float64 numbers or decimal strings, got dtype {x.dtype}")
    if x.dtype.kind in "iu":
        d = x.astype(_np.float64)
        if _np.any(d.astype(x.dtype) != x):
            raise ValueError(f"argument {position}: integers beyond 2^53 are not exact doubles; pass them as strings")
        return d
    return x.astype(_np.float64, copy=False)


def evaluate(name, *arrays, threads=1, return_status=False):
    """Vectorized faithful evaluation of one function of the catalogue.

    name: a function or constant of qwell.names() ("xi_tilde", "f_esc", "f_m0", ...; the
    number of arrays picks the signature, f_m0(Omega) or f_m0(Omega, xi)).
    arrays: numpy float64 arrays (anything numpy converts), taken at their exact binary
    value, or arrays of decimal strings, taken as exact decimals; broadcast together.
    threads: split the points over this many threads (the GIL is released).

    Returns a float64 array of the broadcast shape (a numpy.float64 for scalar arguments). Every element is proved to be one of the
    two doubles that bracket the true value at the exact input (faithful rounding; the value
    itself when it is a double), or NaN where it could not be certified; with
    return_status=True also an int8 array of codes (FAITHFUL, NOT_CERTIFIED, OUTSIDE_DOMAIN,
    NOT_FINITE; STATUS names them). The fast path is the 64-bit first pass of `qwell check`;
    only the elements it does not decide are evaluated again at higher precision.

    >>> qwell.evaluate("xi_tilde", numpy.linspace(0.5, 2.5, 5), 0.25)
    """
    if not isinstance(threads, _numbers.Integral) or isinstance(threads, bool):
        raise ValueError(f"threads: expected a whole number from 1 to 9999, got {threads!r}")
    texts = [_is_text(a) for a in arrays]
    if any(texts) and not all(texts):
        raise ValueError("arrays: give all arguments as numbers (exact binary values) or all as decimal strings")
    if any(texts):
        columns = [_np.asarray(a, dtype=object) for a in arrays]
        columns = [_np.vectorize(lambda s: s.decode() if isinstance(s, bytes) else str(s), otypes=[object])(c)
                   if c.size else c for c in columns]
        broadcast = _np.broadcast_arrays(*columns)
        shape = broadcast[0].shape
        values, status = _qwell._evaluate_decimals(name, [list(b.ravel()) for b in broadcast], int(threads))
    else:
        columns = [_as_binary(a, i + 1) for i, a in enumerate(arrays)]
        broadcast = _np.broadcast_arrays(*columns) if columns else []
        shape = broadcast[0].shape if columns else ()
        values, status = _qwell._evaluate_doubles(name, [_np.ascontiguousarray(b).ravel() for b in broadcast],
                                                  int(threads))
    values, status = values.reshape(shape), status.reshape(shape)
    if shape == ():  # scalars in, numpy scalars out (as numpy's ufuncs)
        values, status = values[()], status[()]
    return (values, status) if return_status else values


def _value_text(v, where):
    if isinstance(v, bool) or v is None:
        raise ValueError(f"{where}: \"value\" must be a number or a string, got {v!r}")
    if isinstance(v, str):
        return v
    if isinstance(v, _numbers.Integral):
        return str(int(v))
    if isinstance(v, _numbers.Real):
        return repr(float(v))  # the shortest decimal that reads back as this double
    raise ValueError(f"{where}: \"value\" must be a number or a string, got {v!r}")


class CheckReport:
    """The report of qwell.check: the verdicts of `qwell check --format json`.

    Attributes: passed (True when every row passes), rows (one dict per row, exactly the
    JSON report's row: line, expr, column, value, reference, reference_radius,
    absolute_error, relative_error, supplied_digits, correct_digits, ulps (the error in
    ulps of ulps_format, a certified upper bound, 3 significant digits), correctly_rounded,
    faithful (in that format; None where undecided), reference_digits, verdict ('pass',
    'fail', 'uncertified'), pass, reason), functions (per function: rows, max_ulps and
    max_ulps_line, how many rows are correctly_rounded and faithful, and how many of each
    are undecided), ulps_format ('binary64' or 'binary32'), hint (the command line's note
    when the decimal default fails values that are faithful doubles, else None), summary
    (rows, passed, failed, uncertified), tolerance (its description). to_json() gives the
    JSON document.
    """

    def __init__(self, raw):
        self.tolerance = raw["tolerance"]
        self.ulps_format = raw["ulps_format"]
        self._row_text = list(raw["rows"])
        self._functions_text = raw["functions"]
        self.rows = [_json.loads(r) for r in self._row_text]
        self.functions = _json.loads(self._functions_text)
        self.hint = raw["hint"] or None
        self.summary = {"rows": len(self.rows), "passed": raw["passed"], "failed": raw["failed"],
                        "uncertified": raw["uncertified"], "complete": True}
        self.passed = raw["failed"] == 0 and raw["uncertified"] == 0

    def __bool__(self):
        return self.passed

    def failures(self):
        """The rows that did not pass (failed or uncertified)."""
        return [r for r in self.rows if not r["pass"]]

    def to_json(self, file="rows"):
        """The document `qwell check FILE --format json` prints for the same rows."""
        s = self.summary
        body = ",\n".join("    " + r for r in self._row_text)
        hint = "  \"hint\": " + _json.dumps(self.hint) + ",\n" if self.hint else ""
        return ("{\n  \"file\": " + _json.dumps(file) + ",\n  \"tolerance\": " + _json.dumps(self.tolerance) +
                ",\n  \"ulps_format\": " + _json.dumps(self.ulps_format) + ",\n  \"rows\": [\n" + body +
                ("\n" if body else "") + "  ],\n  \"functions\": " + self._functions_text + ",\n" + hint +
                "  \"summary\": {\"rows\": " + str(s["rows"]) + ", \"passed\": " + str(s["passed"]) +
                ", \"failed\": " + str(s["failed"]) + ", \"uncertified\": " + str(s["uncertified"]) +
                ", \"complete\": true}\n}\n")

    def __repr__(self):
        s = self.summary
        return (f"CheckReport({s['rows']} rows against {self.tolerance}: {s['passed']} passed, "
                f"{s['failed']} failed, {s['uncertified']} uncertified)")


def _bound_text(x, name):
    """A tolerance's bound as the exact decimal the command line would be given."""
    if x is None or isinstance(x, str):
        return x
    if isinstance(x, bool) or not isinstance(x, _numbers.Real):
        raise ValueError(f"{name}: expected a non-negative decimal such as 1e-12, got {x!r}")
    return str(x) if isinstance(x, _numbers.Integral) else repr(float(x))


def _flag(x, name):
    if not isinstance(x, bool):
        raise ValueError(f"{name}: expected True or False, got {x!r}")
    return x


def check(rows, tolerance=None, digits=None, rel_tol=None, abs_tol=None, ulps=None, faithful_binary64=False,
          faithful_binary32=False, format_bits=None):
    """Another implementation's values against the certified references, as `qwell check`.

    rows: (expr, value) pairs, a list of dicts with "expr" and "value", or a pandas
    DataFrame with those columns. expr is anything qwell.names() lists ("f_s(1.184)"); a
    value given as a string is that exact decimal, an int its digits, a float its repr()
    (the shortest decimal that reads back as that double).
    Tolerance (at most one), the options of `qwell check` with their names:
    faithful_binary64=True (--faithful-binary64: the value read as the nearest double is one
    of the two doubles that bracket the true value; what a double-precision implementation
    should meet), ulps=N (--ulps N: within N ulps of the true value, the ulp Harrison's,
    taken at the true value; 0.5 is correct rounding), faithful_binary32=True
    (--faithful-binary32, for float implementations), None or "faithful" (default: within
    one unit of the value's own last decimal digit), digits=D (at least D correct
    significant digits), rel_tol="1e-12", abs_tol="1e-12" (decimal strings or numbers).
    format_bits=64 or 32 (--format-bits): the binary format of ulps= and of every row's ulp
    figures (default 64; faithful_binary32 implies 32).

    Returns a CheckReport whose rows and per-function summary are exactly
    `qwell check --format json`'s for the JSON input [{"expr": ..., "value": ...}] with row
    i on line i + 1. Raises ValueError ("rows:LINE: ...") for a row that cannot be checked,
    and with the command line's message for contradictory or bad tolerances; a row whose
    reference cannot be certified is 'uncertified', never an exception.

    >>> qwell.check([("K_inv_sqrt2", qwell.evaluate("K_inv_sqrt2"))], faithful_binary64=True).passed
    True
    """
    if hasattr(rows, "to_dict") and hasattr(rows, "columns"):
        rows = rows.to_dict("records")
    pairs = []
    for i, row in enumerate(rows):
        where = f"rows:{i + 1}"
        if isinstance(row, dict):
            if "expr" not in row:
                raise ValueError(f"{where}: object without \"expr\"")
            if "value" not in row:
                raise ValueError(f"{where}: object without \"value\"")
            expr, value = row["expr"], row["value"]
        else:
            try:
                expr, value = row
            except (TypeError, ValueError):
                raise ValueError(f"{where}: expected an (expr, value) pair or a dict, got {row!r}") from None
        if not isinstance(expr, str):
            raise ValueError(f"{where}: \"expr\" must be a string")
        pairs.append((expr, _value_text(value, where)))
    if digits is not None and (isinstance(digits, bool) or not isinstance(digits, _numbers.Integral)):
        raise ValueError(f"digits: expected a whole number from 1 to 1000000, got {digits!r}")
    if format_bits is not None and (isinstance(format_bits, bool) or not isinstance(format_bits, _numbers.Integral)):
        raise ValueError(f"format_bits: expected 64 or 32, got {format_bits!r}")
    return CheckReport(_qwell._check(pairs, tolerance, None if digits is None else int(digits),
                                     _bound_text(rel_tol, "rel_tol"), _bound_text(abs_tol, "abs_tol"),
                                     _bound_text(ulps, "ulps"), _flag(faithful_binary64, "faithful_binary64"),
                                     _flag(faithful_binary32, "faithful_binary32"),
                                     None if format_bits is None else int(format_bits)))


def _decimal_text(x, name):
    if isinstance(x, bool):
        raise ValueError(f"{name}: expected a positive decimal such as 1.184, got {x!r}")
    if isinstance(x, str):
        return x
    if isinstance(x, _numbers.Integral):
        return str(int(x))
    if isinstance(x, _numbers.Real):
        return repr(float(x))  # 1.184 typed is the decimal 1.184
    raise ValueError(f"{name}: expected a positive decimal such as 1.184, got {x!r}")


def escape(Omega, f, T=2000, phase="cos", integrator="reference", certify=False, phi=0, certify_digits=None):
    """Does the particle starting from rest leave the well before T? As `qwell escape`.

    Omega, f, T, phi: decimals (strings are exact; a float means its repr(), 1.184 is 1.184).
    phase: "cos" (Eq. (2)) or "sin" (Eq. (4)). integrator: "reference" (two Taylor runs at
    growing precision: Converged), "taylor-double", "dopri5" or "rkf78" (estimates).
    certify=True adds the proof by validated interval integration (certified,
    certified_verdict, the enclosures as Certified); certify_digits its digits (None: auto).

    Returns an EscapeResult whose attributes are the fields of `qwell escape --format json`.
    The GIL is released while it runs.
    """
    digits = 0 if certify_digits is None else int(certify_digits)
    if certify_digits is not None and digits < 1:
        raise ValueError(f"certify_digits: expected a whole number from 1 to 1000000, got {certify_digits!r}")
    return _qwell._escape(_decimal_text(Omega, "Omega"), _decimal_text(f, "f"), _decimal_text(T, "T"), phase,
                          _decimal_text(phi, "phi"), integrator, bool(certify), digits)


_SCAN_FIELDS = [("Omega", "U40"), ("f", "U40"), ("escaped", "?"), ("t_escape", "f8"), ("t_escape_digits", "i8"),
                ("max_abs_q", "f8"), ("max_energy", "f8"), ("class", "U10"), ("digits_used", "i8"),
                ("xi_tilde", "f8"), ("f_esc", "f8"), ("mechanism", "U4"), ("integrator", "U13")]


def escape_scan(Omega, f, T=2000, phase="cos", integrator="reference", threads=1, dataframe=False, phi=0):
    """escape() over the grid Omega x f (every Omega with every f, Omega outer), as `qwell escape-scan`.

    Omega, f: sequences of decimals (strings exact, floats their repr()). threads: points run
    at once (each escape releases the GIL). Returns a numpy structured array with the fields
    Omega, f (the decimals), escaped, t_escape (NaN without escape), t_escape_digits,
    max_abs_q, max_energy, class, digits_used, xi_tilde, f_esc (nearest doubles of the
    certified values), mechanism, integrator; dataframe=True gives a pandas DataFrame
    instead (ImportError when pandas is not installed).
    """
    if dataframe:
        try:
            import pandas
        except ImportError:
            raise ImportError("escape_scan(dataframe=True) needs pandas; without it, use the structured array") from None
    if not isinstance(threads, _numbers.Integral) or isinstance(threads, bool) or not 1 <= threads <= 9999:
        raise ValueError(f"threads: expected a whole number from 1 to 9999, got {threads!r}")
    points = [(w, x) for w in list(Omega) for x in list(f)]
    run = lambda p: escape(p[0], p[1], T=T, phase=phase, integrator=integrator, phi=phi)  # noqa: E731
    with _futures.ThreadPoolExecutor(max_workers=int(threads)) as pool:
        results = list(pool.map(run, points))
    table = _np.zeros(len(results), dtype=_SCAN_FIELDS)
    for i, r in enumerate(results):
        t = r.t_escape
        table[i] = (r.Omega, r.f, r.escaped, _np.nan if t is None else float(t), r.t_escape_digits or 0,
                    r.max_abs_q, r.max_energy, r.result_class, r.digits_used, float(r.xi_tilde), float(r.f_esc),
                    r.mechanism, r.integrator)
    if dataframe:
        return pandas.DataFrame(table)
    return table
