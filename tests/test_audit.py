"""docs/audit.md is what the pipeline produces now (regenerate with `make audit`)."""

import difflib
import pathlib

from derive.audit import build_report

ROOT = pathlib.Path(__file__).resolve().parents[1]


def test_audit_report_is_current():
    ref = ROOT.parent / "shared" / "reference" / "ddebiftool_point_M.json"
    fresh = build_report(ref if ref.exists() else None)
    committed = (ROOT / "docs" / "audit.md").read_text()
    if fresh != committed:
        diff = "".join(difflib.unified_diff(committed.splitlines(True), fresh.splitlines(True),
                                            "docs/audit.md", "regenerated", n=1))
        raise AssertionError(f"docs/audit.md is stale; run `make audit`\n{diff[:4000]}")


def test_resonant_cubic_coefficient_is_real_at_the_hopf_point():
    """At a root of (8), the tanh argument's resonant amplitude is omega^2 + a + b (real), so
    the R^2 Rbar secular coefficient is real: a structural check of (31)."""
    from derive import audit
    from derive import comparison as C

    z = audit._num(C.compare("secular_31_cubic").derived, audit._point_m_substitution())
    assert abs(z.imag) <= 1e-12 * abs(z.real)
