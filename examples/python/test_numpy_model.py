"""The numpy model tested against qwell's certified values, as a maintainer's CI would."""
import numpy as np
import numpy_model
import qwell


def test_xi_tilde_at_10000_random_points():
    rng = np.random.default_rng(20)
    Omega, f = rng.uniform(0.5, 2.5, 10_000), rng.uniform(0.01, 1.5, 10_000)
    reference, status = qwell.evaluate("xi_tilde", Omega, f, return_status=True)
    assert (status == qwell.FAITHFUL).all()
    # float64 and a closed-form cubic: good to about 1e-9 relative, worse only beside the double root at f_s.
    far_from_double_root = np.abs(f / numpy_model.f_s(Omega) - 1) > 1e-3
    np.testing.assert_allclose(numpy_model.xi_tilde(Omega, f)[far_from_double_root],
                               reference[far_from_double_root], rtol=1e-9, atol=0)


def test_escape_envelope_table_passes_check():
    Omega = [f"{i // 100}.{i % 100:02d}" for i in range(50, 251)]
    values = numpy_model.f_esc(np.array([float(w) for w in Omega]))
    report = qwell.check([(f"f_esc({w})", v) for w, v in zip(Omega, values)], digits=12)
    assert report.passed, report.failures()[:3]
    assert report.summary["rows"] == 201
