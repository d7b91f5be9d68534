"""escape and escape_scan: the command line's answers, from the typed results."""
import math

import numpy as np
import pytest
import qwell


def same_fields(result, j):
    """The fields whose meaning is stable (numbers compared as numbers, whatever their JSON form)."""
    assert result.escaped == j["escaped"]
    assert result.result_class == j["class"]
    assert result.integrator == j["integrator"]
    assert result.mechanism == j["mechanism"]
    assert result.digits_used == int(j["digits_used"])
    assert result.xi_tilde.value == str(j["xi_tilde"]) and result.f_esc.value == str(j["f_esc"])
    assert math.isclose(result.max_abs_q, float(j["max_abs_q"]), rel_tol=1e-12)
    if j["t_escape"] is None:
        assert result.t_escape is None
    else:
        assert math.isclose(float(result.t_escape), float(j["t_escape"]), rel_tol=1e-12)


@pytest.mark.parametrize("Omega,f,T,integrator", [("1.184", "0.25", "60", "taylor-double"),
                                                  ("1.0", "0.5", "40", "reference"),
                                                  ("1.3", "0.05", "30", "dopri5")])
def test_escape_is_the_command_lines(cli, Omega, f, T, integrator):
    j = cli.json("escape", "--Omega", Omega, "--f", f, "--T", T, "--integrator", integrator)
    r = qwell.escape(Omega, f, T=T, integrator=integrator)
    same_fields(r, j)
    if integrator == "reference" and r.escaped:
        assert isinstance(r.t_escape, qwell.Converged) and r.t_escape.value == j["t_escape"]
        assert r.t_escape.digits == int(j["t_escape_digits"])
    assert isinstance(r.xi_tilde, qwell.Certified) and r.xi_tilde.certified


def test_certified_escape_is_the_command_lines(cli):
    j = cli.json("escape", "--Omega", "1.0", "--f", "0.5", "--T", "20", "--certify")
    r = qwell.escape("1.0", "0.5", T=20, certify=True)
    same_fields(r, j)
    assert r.certified == j["certified"] and r.certified_verdict == j["certified_verdict"]
    assert r.certified_digits_used == int(j["certified_digits_used"])
    if r.certified_verdict == "escape":
        lo, hi = (float(x) for x in j["t_escape_enclosure"])  # [lower, upper], two decimal strings
        assert lo <= float(r.t_escape_enclosure) <= hi


def test_escape_scan_is_escape_point_by_point():
    table = qwell.escape_scan(["1.0", "1.184"], ["0.1", 0.25], T=30, integrator="taylor-double", threads=2)
    assert table.shape == (4,) and list(table["f"]) == ["0.1", "0.25", "0.1", "0.25"]
    one = qwell.escape("1.184", "0.25", T=30, integrator="taylor-double")
    assert table[3]["escaped"] == one.escaped and table[3]["max_abs_q"] == one.max_abs_q
    assert table[3]["xi_tilde"] == float(one.xi_tilde)


def test_bad_input_messages():
    with pytest.raises(ValueError, match="Omega: expected a positive decimal such as 1.184, got '-1'"):
        qwell.escape(-1, 0.2)
    with pytest.raises(ValueError, match="integrator: expected reference, taylor-double, dopri5 or rkf78"):
        qwell.escape(1, 0.2, integrator="euler")
    with pytest.raises(ValueError, match="phase: expected cos or sin"):
        qwell.escape(1, 0.2, phase="tan")
    with pytest.raises(ValueError, match="T: expected a horizon of at most 100000"):
        qwell.escape(1, 0.2, T="1e6")
