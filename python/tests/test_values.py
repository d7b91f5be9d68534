"""constant, eval, names: the certified values of `qwell eval`."""
import pytest
import qwell
import support


def test_beta_to_40_digits_is_the_command_lines(cli):
    beta = qwell.constant("beta", 40)
    j = cli.json("eval", "beta", "--digits", "40")
    assert beta.certified and beta.digits == 40
    assert (beta.value, beta.radius) == (j["value"], j["radius"])
    assert str(beta) == j["value"]


def test_float_is_the_nearest_double():
    for name in ("beta", "alpha", "Omega_hat", "f_hat", "Omega_star"):
        x = qwell.constant(name, 30)
        lo, hi = support.enclosure(x)
        assert support.nearest_double_decided(float(x), lo, hi), name


def test_eval_with_mechanism_matches_the_command_line(cli):
    x = qwell.eval("xi_tilde(1.184, 0.25)", 20)
    j = cli.json("eval", "xi_tilde(1.184, 0.25)", "--digits", "20")
    assert (x.value, x.radius, x.mechanism, x.escaped) == (j["value"], j["radius"], j["mechanism"], j["escaped"])


def test_not_certified_is_a_status_not_an_exception(cli):
    x = qwell.eval("C(1e10000, 0.5, 1, 0.25)", 10)
    assert not x.certified and "budget" in x.reason
    j = cli.json("eval", "C(1e10000, 0.5, 1, 0.25)", "--digits", "10")
    assert j["certified"] is False and x.reason == j["reason"]


def test_names_are_what_eval_list_lists(cli):
    listed = cli("eval", "--list").stdout.splitlines()
    # the first column, 28 characters wide, up to the blank line before the limits
    rows = listed[1:listed.index("")]
    assert [n["signature"] for n in qwell.names()] == [line[:28].strip() for line in rows]
    assert [n["equation"] for n in qwell.names()] == [line[29:39].strip() for line in rows]
    assert {"signature", "equation", "domain", "description", "params"} <= set(qwell.names()[0])


def test_digits_out_of_range_is_a_value_error():
    with pytest.raises(ValueError, match="digits: expected a whole number from 1 to 1000000, got 0"):
        qwell.constant("beta", 0)
