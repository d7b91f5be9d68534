"""check: the same verdicts as `qwell check`, identical in the JSON form, in every mode."""
import csv
import decimal
import io
import json
import math
import re

import numpy as np

import pytest
import qwell

ROWS = [("beta", "0.7869"), ("beta", "0.7870"), ("f_s(1.184)", 0.25091319166138776), ("alpha", 1),
        ("xi_tilde(1.184, 0.25)", "0.128934959819737"), ("f_esc(2.2)", "1.2016416089"),
        ("C(1e10000, 0.5, 1, 0.25)", "0.5"), ("Omega_hat", "1.9063"),
        ("K_inv_sqrt2", 1.8540746773013717), ("K_inv_sqrt2", 1.8540746773013719), ("f_s(1.184)", "0.2509132")]


def cli_report(cli, tmp_path, rows, *options):
    # The JSON input check() reads: row i on line i + 1.
    text = "[" + ",\n".join(json.dumps({"expr": e, "value": v if isinstance(v, str) else repr(v)},
                                       separators=(",", ":")) for e, v in rows) + "]\n"
    path = tmp_path / "rows.json"
    path.write_text(text)
    return cli.json("check", str(path), *options), str(path)


MODES = [((), {}), (("--digits", "12"), {"digits": 12}), (("--rel-tol", "1e-9"), {"rel_tol": "1e-9"}),
         (("--abs-tol", "0.001"), {"abs_tol": 1e-3}), (("--ulps", "1"), {"ulps": 1}),
         (("--ulps", "0.5"), {"ulps": 0.5}), (("--ulps", "4", "--format-bits", "32"), {"ulps": "4", "format_bits": 32}),
         (("--faithful-binary64",), {"faithful_binary64": True}),
         (("--faithful-binary32",), {"faithful_binary32": True}), (("--format-bits", "32"), {"format_bits": 32})]


@pytest.mark.parametrize("options,kwargs", MODES, ids=[" ".join(o) or "default" for o, _ in MODES])
def test_identical_to_the_command_lines_json(cli, tmp_path, options, kwargs):
    expected, path = cli_report(cli, tmp_path, ROWS, *options)
    report = qwell.check(ROWS, **kwargs)
    assert report.rows == expected["rows"]
    assert report.tolerance == expected["tolerance"]
    assert report.ulps_format == expected["ulps_format"]
    assert report.functions == expected["functions"]
    assert report.hint == expected.get("hint")
    assert report.summary == expected["summary"]
    assert report.to_json(path) == cli("check", path, *options, "--format", "json").stdout
    assert report.passed == (expected["summary"]["failed"] == 0 and expected["summary"]["uncertified"] == 0)


def test_row_forms_and_verdicts():
    as_dicts = qwell.check([{"expr": e, "value": v} for e, v in ROWS])
    assert as_dicts.rows == qwell.check(ROWS).rows
    verdicts = [r["verdict"] for r in as_dicts.rows]
    assert verdicts[:2] == ["pass", "fail"] and verdicts[6] == "uncertified"
    assert not as_dicts.passed and len(as_dicts.failures()) == verdicts.count("fail") + verdicts.count("uncertified")
    good = qwell.check([("beta", "0.7869"), ("f_s(1.184)", qwell.eval("f_s(1.184)", 16).value)])
    assert good.passed and good.rows[1]["correct_digits"] >= 15 and good.rows[1]["supplied_digits"] == 16


def test_bad_rows_are_value_errors_with_the_command_lines_message(cli, tmp_path):
    rows = [("beta", "0.78"), ("f_s(0)", "1")]
    path = tmp_path / "bad.json"
    path.write_text("[" + ",\n".join(json.dumps({"expr": e, "value": v}) for e, v in rows) + "]\n")
    message = cli("check", str(path), expect=(2,)).stderr.strip()
    with pytest.raises(ValueError) as e:
        qwell.check(rows)
    assert str(e.value) == "rows:2: f_s(Omega): Omega must satisfy Omega > 0, got 0"
    assert str(e.value).split(":", 2)[2] in message
    with pytest.raises(ValueError, match="unknown name 'bta'"):
        qwell.check([("bta", "0.78")])
    with pytest.raises(ValueError, match="value"):
        qwell.check([("beta", None)])
    with pytest.raises(ValueError, match="at most one of ulps, faithful_binary64, faithful_binary32, rel_tol, abs_tol"):
        qwell.check(ROWS, digits=3, rel_tol="1e-3")
    with pytest.raises(ValueError, match="rel_tol: expected a non-negative decimal"):
        qwell.check(ROWS, rel_tol="-1")
    with pytest.raises(ValueError, match="no rows"):
        qwell.check([])


def bracketing_doubles(name):
    """The nearest double to a constant and its neighbour on the true value's other side."""
    c = qwell.constant(name, 40)
    nearest = float(c)
    toward = math.inf if decimal.Decimal(c.value) > decimal.Decimal(nearest) else -math.inf
    return nearest, math.nextafter(nearest, toward)


def test_ulp_figures_and_the_per_function_summary():
    # The two doubles bracketing K(1/sqrt2): both faithful, one correctly rounded; a double two
    # steps away fails both.
    nearest, other = bracketing_doubles("K_inv_sqrt2")
    beyond = math.nextafter(other, other + (other - nearest))
    rows = [("K_inv_sqrt2", nearest), ("K_inv_sqrt2", other), ("beta", float(qwell.constant("beta", 40))),
            ("K_inv_sqrt2", beyond)]
    binary = qwell.check(rows, faithful_binary64=True)
    assert binary.ulps_format == "binary64"
    assert [r["pass"] for r in binary.rows] == [True, True, True, False]
    assert [r["faithful"] for r in binary.rows] == [True, True, True, False]
    assert [r["correctly_rounded"] for r in binary.rows] == [True, False, True, False]
    assert float(binary.rows[0]["ulps"]) <= 0.5 < float(binary.rows[1]["ulps"]) <= 1 < float(binary.rows[3]["ulps"])
    K = binary.functions[0]
    assert (K["function"], K["rows"], K["faithful"], K["correctly_rounded"]) == ("K_inv_sqrt2", 3, 2, 1)
    assert (K["max_ulps"], K["max_ulps_line"]) == (binary.rows[3]["ulps"], 4)
    assert binary.functions[1]["function"] == "beta" and len(binary.functions) == 2
    assert not qwell.check(rows[:2], ulps="0.5").passed and qwell.check(rows[:2], ulps=1).passed
    assert qwell.check(rows, format_bits=32).ulps_format == "binary32"


def test_the_hint_names_faithful_binary64(cli, tmp_path):
    # The decimal default judges a 17-digit repr by its 17th digit, so it fails some of the
    # bracketing doubles of the constants; the report (as the command line's) says they are
    # faithful doubles and names the mode that judges them as such.
    constants = [s["name"] for s in qwell.names() if not s["params"] and qwell.constant(s["name"], 40).certified]
    rows = [(name, d) for name in constants for d in bracketing_doubles(name)]
    report = qwell.check(rows)
    expected, _ = cli_report(cli, tmp_path, rows)
    assert report.summary["failed"] > 0 and report.hint == expected["hint"]
    assert report.hint.startswith(f"{report.summary['failed']} failed rows have 16 or 17 significant digits")
    assert "--faithful-binary64" in report.hint
    assert qwell.check(rows, faithful_binary64=True).passed and qwell.check(rows, faithful_binary64=True).hint is None


def python_spelling(message):
    """The command line's message with its options spelled as qwell.check's keywords."""
    return re.sub(r"--([a-z0-9-]+)", lambda m: m.group(1).replace("-", "_"), message)


@pytest.mark.parametrize("options,kwargs", [
    (("--ulps", "1", "--faithful-binary64"), {"ulps": 1, "faithful_binary64": True}),
    (("--faithful-binary32", "--digits", "3"), {"faithful_binary32": True, "digits": 3}),
    (("--ulps", "-1"), {"ulps": "-1"}), (("--ulps", "x"), {"ulps": "x"}),
    (("--format-bits", "16"), {"format_bits": 16}),
    (("--faithful-binary64", "--format-bits", "32"), {"faithful_binary64": True, "format_bits": 32}),
    (("--faithful-binary32", "--format-bits", "64"), {"faithful_binary32": True, "format_bits": 64})])
def test_bad_tolerances_have_the_command_lines_message(cli, tmp_path, options, kwargs):
    _, path = cli_report(cli, tmp_path, ROWS[:1])
    message = cli("check", path, *options, expect=(2,)).stderr.strip()
    with pytest.raises(ValueError) as e:
        qwell.check(ROWS[:1], **kwargs)
    assert python_spelling(message).endswith(str(e.value)), (message, str(e.value))


def test_bad_tolerance_types():
    with pytest.raises(ValueError, match="faithful_binary64: expected True or False"):
        qwell.check(ROWS[:1], faithful_binary64="yes")
    with pytest.raises(ValueError, match="format_bits: expected 64 or 32"):
        qwell.check(ROWS[:1], format_bits="32")
    with pytest.raises(ValueError, match="tolerance='faithful' excludes ulps"):
        qwell.check(ROWS[:1], tolerance="faithful", ulps=1)


def exact(x):
    return str(decimal.Decimal(float(x)))  # the exact decimal of the double


def test_evaluate_passes_faithful_binary64_by_construction(cli):
    # Issue 22: evaluate's doubles are faithful, so rows of them pass --faithful-binary64, in
    # qwell.check and in `qwell check -` alike.
    rng = np.random.default_rng(22)
    points = {"xi_tilde": [rng.uniform(0.5, 2.5, 12), 10.0 ** rng.uniform(-8, 0.2, 12)],
              "f_esc": [10.0 ** rng.uniform(-2, 2, 12)], "f_s": [10.0 ** rng.uniform(-3, 3, 12)],
              "omega": [rng.uniform(0, 1, 12)], "J": [10.0 ** rng.uniform(-300, 0, 12)]}  # J: results to 1e-225
    rows = []
    for name, args in points.items():
        values, status = qwell.evaluate(name, *args, return_status=True)
        for i in range(len(values)):
            if status[i] == qwell.FAITHFUL:
                rows.append((f"{name}({', '.join(exact(a[i]) for a in args)})", repr(float(values[i]))))
    assert len(rows) >= 50
    report = qwell.check(rows, faithful_binary64=True)
    assert report.passed, report.failures()
    assert all(r["faithful"] is True for r in report.rows)
    assert {f["function"] for f in report.functions} == set(points)
    text = io.StringIO()
    writer = csv.writer(text, lineterminator="\n")
    writer.writerow(["expr", "value"])
    writer.writerows(rows)
    p = cli("check", "-", "--faithful-binary64", input=text.getvalue(), expect=(0,))
    assert f"{len(rows)} cells checked" in p.stdout and f"{len(rows)} passed, 0 failed, 0 uncertified" in p.stdout
