"""Property test of issue 14: for parameter sets with zeros, tiny and huge values, at random
delays, the crossing bookkeeping (unstable roots just above zero delay + 2 x the directions of
the crossings below the delay) equals the spectral method's count of unstable roots, for
every backend, and the backends agree on what they refuse.

Hypothesis draws the parameters (derandomised: the same examples on every run, so a failure
is reproducible); the explicit examples are
the items of the issue (F = 0, D = 0, k_f tiny, D = 5e-324, D = 1e-300, k_t = 0).  Points on
the static boundary (12), where lambda = 0 is a root at every delay, and delays within 1e-3
(relative) of a crossing, where a root is too close to the axis for either count to be
judged, are left out; so are counts the spectral method cannot hold (more than 8)."""

from __future__ import annotations

import math

import pytest

pytestmark = pytest.mark.slow
hypothesis = pytest.importorskip(
    "hypothesis", reason="hypothesis (a pinned dev dependency: make setup) is not installed")
from hypothesis import HealthCheck, assume, example, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

from derive.analysis import analyze  # noqa: E402
from derive.backends import get_backend  # noqa: E402
from derive.models import load  # noqa: E402
from derive.numeric.linear import SpectralOptions, unstable_root_count  # noqa: E402
from derive.numeric.rhs import model_functions  # noqa: E402
from derive.parameters import POINT_M, ParameterError, PhysicalParameters  # noqa: E402

TAU_MAX = 1.0
#: the examples hypothesis draws per backend (about 0.1 s each)
EXAMPLES = 60
SPECIAL = st.sampled_from([0.0, 5e-324, 1e-300, 1e-12, 1e-3])
SPECTRAL = SpectralOptions(nodes=60, count=12)
_spectral: dict = {}


def mixed(lo: float, hi: float, huge_lo: float, huge_hi: float) -> st.SearchStrategy:
    return st.one_of(SPECIAL, st.floats(lo, hi), st.floats(huge_lo, huge_hi))


PARAMETERS = st.fixed_dictionaries({
    "kt": mixed(100.0, 1000.0, 1e4, 1e6), "kf": mixed(10.0, 5000.0, 1e4, 1e6),
    "F": mixed(1e-4, 0.05, 0.1, 10.0), "P": mixed(1.0, 40.0, 100.0, 1000.0),
    "D": mixed(0.5, 15.0, 30.0, 300.0),
    # J_A = 1e-3 puts roots at |lambda| ~ 1e5, beyond what the spectral nodes resolve (the
    # three backends agree there, the spectral count does not): 20 .. 120 and 1e4 kg m^2
    "JA": st.one_of(st.floats(20.0, 120.0), st.just(1e4)),
})
DELAYS = st.lists(st.floats(1e-3, TAU_MAX), min_size=1, max_size=3)
ISSUE_EXAMPLES = [{"F": 0.0}, {"D": 0.0}, {"kf": 0.001}, {"D": 5e-324}, {"D": 1e-300},
                  {"kt": 0.0}, {"F": 0.0, "kf": 0.0}, {"P": 40.0, "D": 15.0}]


def outcome(p: PhysicalParameters, backend: str) -> object:
    """The analysis, or the kind of refusal (every refusal is an ArithmeticError or a
    ValueError with one line)."""
    try:
        return analyze(p, TAU_MAX, backend=backend)
    except (ArithmeticError, ValueError) as exc:
        assert str(exc) and "\n" not in str(exc)
        return "refused"


def check(values: dict, taus: list[float], backend: str) -> None:
    try:
        p = POINT_M.replace(**values)
    except ParameterError:
        assume(False)
        return
    ref = outcome(p, "python")
    got = outcome(p, backend)
    assert (got == "refused") == (ref == "refused"), (values, backend, got, ref)
    if ref == "refused":
        return
    assert got.on_static_boundary == ref.on_static_boundary, values
    assume(not ref.on_static_boundary)
    a, b, _, f_r = get_backend("python", load("paper")).derived_parameters(p, 0.0)
    assume(abs(p.P + f_r - a - b) > 1e-6 * (p.P + abs(f_r) + abs(a + b)))
    mf = model_functions("paper", p, source="casadi")
    for tau in taus:
        near = [x.tau for x in ref.crossings if abs(x.tau - tau) <= 1e-3 * tau]
        if near:
            continue
        n_ref = ref.unstable_roots_at_zero_delay + 2 * sum(x.direction for x in ref.crossings
                                                           if x.tau < tau)
        n_got = got.unstable_roots_at_zero_delay + 2 * sum(x.direction for x in got.crossings
                                                           if x.tau < tau)
        if n_ref > 8:
            continue
        key = (tuple(sorted(values.items())), tau)
        if key not in _spectral:  # the backends draw the same examples: counted once
            _spectral[key] = unstable_root_count(mf, tau, SPECTRAL)
        spectral = _spectral[key]
        assert n_got == spectral, (values, tau, backend, n_got, spectral)
        assert n_ref == spectral, (values, tau, "python", n_ref, spectral)
    if ref.tau_c is not None and got.tau_c is not None:
        assert math.isclose(got.tau_c, ref.tau_c, rel_tol=1e-9), (values, got.tau_c, ref.tau_c)
    assert (got.tau_c is None) == (ref.tau_c is None), (values, got.tau_c, ref.tau_c)


def _property(backend: str):  # noqa: ANN202
    @settings(max_examples=EXAMPLES, deadline=None, derandomize=True, database=None,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
    @given(values=PARAMETERS, taus=DELAYS)
    def run(values: dict, taus: list[float]) -> None:
        check(values, taus, backend)

    for values in ISSUE_EXAMPLES:
        run = example(values=values, taus=[0.1, 0.13, 0.5, 0.99])(run)
    return run


test_bookkeeping_equals_spectral_count_python = _property("python")
test_bookkeeping_equals_spectral_count_casadi = _property("casadi")
test_bookkeeping_equals_spectral_count_c = _property("c")
