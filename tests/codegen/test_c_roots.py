"""Root solving in C: frequencies of (17), crossings, tau_c and omega_c against an
independent high-precision reference (mpmath roots of the lambdified (17), (15), (16), (19)),
and Table 2 through the C backend."""

from __future__ import annotations

import math

import mpmath as mp
import pytest
from codegen_helpers import pvec, random_parameters

from derive.parameters import POINT_M, TABLE_2_KF

TAU_MAX = 3.0
RTOL = 1e-9


def reference_frequencies(refs, p):
    """Positive roots omega of (17) from mpmath at 40 digits, with theta = atan2(sin, cos)."""
    with mp.workdps(40):
        v = [mp.mpf(x) for x in pvec(p)]
        coeffs = [mp.mpf(1)] + [f(*v) for f in refs.mp_alphas]
        out = []
        for s in mp.polyroots(coeffs, maxsteps=200, extraprec=200):
            if abs(mp.im(s)) > mp.mpf(10) ** -25 or mp.re(s) <= 0:
                continue
            w = mp.sqrt(mp.re(s))
            c, sn = (f(*v, w) for f in refs.mp_harmonic)
            out.append((w, mp.atan2(sn, c) % (2 * mp.pi)))
        return sorted(out), v


def reference_crossings(refs, p, tau_max):
    """Crossings from mpmath: exact (17) roots, atan2 branch (18), sign of (19)."""
    freqs, v = reference_frequencies(refs, p)
    out = []
    with mp.workdps(40):
        for w, theta in freqs:
            k = 0
            while (theta + 2 * k * mp.pi) / w <= tau_max:
                tau = (theta + 2 * k * mp.pi) / w
                if tau > 0:
                    sens = refs.mp_sensitivity(*v, 1j * w, tau)
                    out.append((float(tau), float(w), int(mp.sign(mp.re(sens)))))
                k += 1
    return sorted(out)


def reference_tau_c(refs, lib, p, tau_max):
    n = lib.unstable_roots_at_zero_delay(p)
    for tau, w, d in reference_crossings(refs, p, tau_max):
        n_new = n + 2 * d
        if n == 0 and n_new > 0:
            return tau, w
        n = n_new
    return None


def test_point_m_table_2(lib):
    st, h = lib.hopf_point(POINT_M, 1.0)
    assert st == 0
    assert h["tau_c"] == pytest.approx(0.1127864, abs=5e-8)
    assert h["omega_c"] == pytest.approx(3.09107, abs=1e-5)
    assert h["re_gamma"] == pytest.approx(2.31546, abs=1e-5)
    assert h["re_delta"] == pytest.approx(-360.365, abs=1e-3)
    assert h["supercritical"] == 1


@pytest.mark.parametrize("kf,tau_c,freq,re_gamma", [
    (250, 0.1212, 0.411, 2.358), (500, 0.1127, 0.492, 2.315), (1000, 0.1061, 0.558, 2.292),
    (2500, 0.1006, 0.615, 2.278), (5000, 0.0984, 0.638, 2.272)])
def test_table_2_through_the_c_backend(kf, tau_c, freq, re_gamma):
    from derive.codegen.cli import analyze_with_backend

    assert kf in TABLE_2_KF
    r = analyze_with_backend(POINT_M.replace(kf=float(kf)), "c", tau_max=1.0)
    assert math.floor(r["tau_c"] * 1e4) / 1e4 == pytest.approx(tau_c, abs=1e-12)  # truncated
    assert r["freq_hz"] == pytest.approx(freq, abs=1e-3)
    assert r["re_gamma"] == pytest.approx(re_gamma, abs=1e-3)
    assert r["criticality"] == "supercritical"
    assert r["stable_at_zero_delay"] is True


def test_frequency_roots_match_the_reference(lib, refs):
    for p in random_parameters(200, seed=11):
        st, w = lib.frequency_roots(p)
        assert st == 0
        ref = [float(x) for x, _ in reference_frequencies(refs, p)[0]]
        assert len(w) == len(ref), (p, w, ref)
        for x, r in zip(w, ref, strict=True):
            assert x == pytest.approx(r, rel=1e-11), (p, w, ref)


def test_tau_c_and_omega_c_at_1000_random_points(lib, refs, points):
    found = 0
    worst = 0.0
    for p in points:
        ref = reference_tau_c(refs, lib, p, TAU_MAX)
        st, h = lib.hopf_point(p, TAU_MAX)
        if ref is None:
            assert st == 5, (p, st, h)  # NO_CROSSING
            continue
        assert st == 0, (p, st)
        found += 1
        worst = max(worst, abs(h["tau_c"] / ref[0] - 1), abs(h["omega_c"] / ref[1] - 1))
    assert found >= 900
    assert worst < RTOL, worst


def test_all_crossings_match_the_reference(lib, refs):
    for p in random_parameters(100, seed=5):
        st, xs = lib.crossings(p, 10.0)
        assert st == 0
        ref = reference_crossings(refs, p, 10.0)
        assert len(xs) == len(ref), p
        for x, (tau, w, d) in zip(xs, ref, strict=True):
            assert x["tau"] == pytest.approx(tau, rel=RTOL)
            assert x["omega"] == pytest.approx(w, rel=RTOL)
            assert x["direction"] == d


def test_buffer_and_limits(lib):
    st, xs = lib.crossings(POINT_M, 50.0, capacity=1)  # grows the buffer on BUFFER_TOO_SMALL
    assert st == 0 and len(xs) > 20
    assert [x["tau"] for x in xs] == sorted(x["tau"] for x in xs)
    st, _ = lib.crossings(POINT_M, 1e300)
    assert lib.status_name(st) == "LIMIT_REACHED"
    st, _ = lib.hopf_point(POINT_M, 0.05)
    assert lib.status_name(st) == "NO_CROSSING"
    st, _ = lib.hopf_point(POINT_M, float("nan"))
    assert lib.status_name(st) == "INVALID_ARGUMENT"


def test_batch_equals_single_calls(lib, points):
    import numpy as np

    pts = np.array([pvec(p) for p in points[:200]])
    status, res = lib.hopf_point_batch(pts, TAU_MAX)
    for i, p in enumerate(points[:200]):
        st, h = lib.hopf_point(p, TAU_MAX)
        assert st == status[i]
        if st == 0:
            assert res["tau_c"][i] == h["tau_c"] and res["re_delta"][i] == h["re_delta"]


def test_unstable_root_counts_c_vs_numpy_grid():
    """Chart counts through the generated C equal the vectorised numpy ones on a (P, D) grid
    that includes the degenerate row D = 0 (roots on the axis at tau = 0)."""
    import numpy as np

    from derive.charts import pd_chart
    from derive.numeric.linear import unstable_root_count
    from derive.parameters import POINT_M

    c = pd_chart(POINT_M, 0.1, resolution=100, backend="c")
    assert np.all(c.counts >= 0)  # every point solved (status OK)
    assert np.array_equal(c.counts,
                          pd_chart(POINT_M, 0.1, resolution=100, backend="python").counts)
    for i, j in ((0, 0), (0, 57), (30, 3), (70, 99), (99, 99), (45, 12)):  # row 0 is D = 0
        p = POINT_M.replace(P=float(c.P[j]), D=float(c.D[i]))
        assert c.counts[i, j] == unstable_root_count(p, 0.1), (c.P[j], c.D[i])
