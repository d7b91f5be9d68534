"""check: the same verdicts as `qwell check`, identical in the JSON form."""
import json

import pytest
import qwell

ROWS = [("beta", "0.7869"), ("beta", "0.7870"), ("f_s(1.184)", 0.25091319166138776), ("alpha", 1),
        ("xi_tilde(1.184, 0.25)", "0.128934959819737"), ("f_esc(2.2)", "1.2016416089"),
        ("C(1e10000, 0.5, 1, 0.25)", "0.5"), ("Omega_hat", "1.9063")]


def cli_report(cli, tmp_path, rows, *options):
    # The JSON input check() reads: row i on line i + 1.
    text = "[" + ",\n".join(json.dumps({"expr": e, "value": v if isinstance(v, str) else repr(v)},
                                       separators=(",", ":")) for e, v in rows) + "]\n"
    path = tmp_path / "rows.json"
    path.write_text(text)
    return cli.json("check", str(path), *options), str(path)


@pytest.mark.parametrize("options,kwargs", [((), {}), (("--digits", "12"), {"digits": 12}),
                                            (("--rel-tol", "1e-9"), {"rel_tol": "1e-9"}),
                                            (("--abs-tol", "0.001"), {"abs_tol": 1e-3})])
def test_identical_to_the_command_lines_json(cli, tmp_path, options, kwargs):
    expected, path = cli_report(cli, tmp_path, ROWS, *options)
    report = qwell.check(ROWS, **kwargs)
    assert report.rows == expected["rows"]
    assert report.tolerance == expected["tolerance"]
    assert report.summary == expected["summary"]
    assert json.loads(report.to_json(path)) == expected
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
    with pytest.raises(ValueError, match="at most one of digits, rel_tol, abs_tol"):
        qwell.check(ROWS, digits=3, rel_tol="1e-3")
    with pytest.raises(ValueError, match="rel_tol: expected a non-negative decimal"):
        qwell.check(ROWS, rel_tol="-1")
    with pytest.raises(ValueError, match="no rows"):
        qwell.check([])
