"""docs/audit.md is what the pipeline produces now (regenerate with `make audit`)."""

import difflib
import pathlib

import pytest

from derive.paper.audit import build_report

ROOT = pathlib.Path(__file__).resolve().parents[1]


@pytest.mark.slow
def test_audit_report_is_current():
    fresh = build_report()
    committed = (ROOT / "docs" / "audit.md").read_text()
    if fresh != committed:
        diff = "".join(difflib.unified_diff(committed.splitlines(True), fresh.splitlines(True),
                                            "docs/audit.md", "regenerated", n=1))
        raise AssertionError(f"docs/audit.md is stale; run `make audit`\n{diff[:4000]}")


def test_resonant_cubic_coefficient_is_real_at_the_hopf_point():
    """At a root of (8), the tanh argument's resonant amplitude is omega^2 + a + b (real), so
    the R^2 Rbar secular coefficient is real: a structural check of (31)."""
    from derive.paper import audit
    from derive.paper import comparison as C

    z = audit._num(C.compare("secular_31_cubic").derived, audit._point_m_substitution())
    assert abs(z.imag) <= 1e-12 * abs(z.real)


def test_model_table_has_one_row_per_shipped_model():
    """The model-description section: one row per shipped description, and the numbers in it
    (computed, not parsed back) within their tolerances: numeric vs analytic tau_c, the two
    routes to Delta, continuation vs (36) near tau_c, a branch that ends at the saddles."""
    from derive.models import shipped_models
    from derive.paper import audit

    text = (ROOT / "docs" / "audit.md").read_text()
    section = text.split("## Model descriptions", 1)[1].split("\n## ", 1)[0]
    table = [line for line in section.splitlines() if line.startswith("| `")]
    names = shipped_models()
    assert [line.split("`")[1] for line in table] == list(names)
    rows = audit.model_rows()  # cached: shared with build_report above
    assert tuple(r.name for r in rows) == names
    for r in rows:
        # measured: tau_c <= 2.2e-16, the two routes <= 3.6e-16, (36) at 3e-6 s 4.9e-5 ...
        # 1.5e-4, the last orbit within 2.0e-4 of the saddle (1.2e-7 or less but delays_1_3_3)
        assert r.tau_c_difference <= 2e-15, (r.name, r.tau_c_difference)
        assert r.route_difference <= 4e-15, (r.name, r.route_difference)
        assert 0 < r.law_dtau <= 1e-5 and abs(r.law_error) <= 1.5e-3, (r.name, r.law_error)
        assert abs(r.last_amplitude / r.saddle - 1) <= 2e-3, (r.name, r.last_amplitude)
        assert r.analysis.tau_c < r.saddle_tau < r.analysis.tau_c + 0.05, (r.name, r.saddle_tau)
