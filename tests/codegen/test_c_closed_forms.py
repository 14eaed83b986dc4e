"""Compiled generated C vs lambdified SymPy at 1000 random physical points: 1e-12 relative."""

from __future__ import annotations

import numpy as np
import pytest
from codegen_helpers import N_POINTS, pvec

RTOL = 1e-12


@pytest.fixture(scope="module")
def args(points):
    rng = np.random.default_rng(7)
    n = len(points)
    return {
        "P": np.array([pvec(p) for p in points]).T,
        "tau": rng.uniform(0.05, 0.5, n), "omega": rng.uniform(0.5, 10.0, n),
        "lre": rng.uniform(-2.0, 2.0, n), "lim": rng.uniform(-10.0, 10.0, n),
        "states": rng.uniform(-0.3, 0.3, (4, n)), "vel": rng.uniform(-2.0, 2.0, n),
        "moment": rng.uniform(-50.0, 50.0, n),
    }


def rel(c, ref, scale=None):
    c, ref = np.asarray(c, dtype=complex), np.asarray(ref, dtype=complex)
    s = np.abs(ref) if scale is None else np.asarray(scale)
    return np.abs(c - ref) / np.maximum(s, 1e-300)


def collect(lib, name, points, *arg_arrays):
    rows = []
    for i, p in enumerate(points):
        r = lib.call(name, p, *[float(a[i]) for a in arg_arrays])
        assert r.ok, (name, p, r)
        rows.append(r.values)
    return {k: np.array([row[k] for row in rows]) for k in rows[0]}


def test_enough_points(points):
    assert len(points) >= N_POINTS >= 1000


def test_derived_parameters(lib, refs, points, args):
    c = collect(lib, "balance_derived_parameters", points)
    for k, fn in refs.derived.items():
        assert rel(c[k], fn(*args["P"])).max() < RTOL, k


def test_characteristic_function_and_derivatives(lib, refs, points, args):
    lam = args["lre"] + 1j * args["lim"]
    c = collect(lib, "balance_characteristic_function", points, args["tau"], args["lre"],
                args["lim"])
    for key, fn in (("value", refs.characteristic), ("d_lambda", refs.d_lambda),
                    ("d_tau", refs.d_tau)):
        ref = fn(*args["P"], lam, args["tau"])
        assert rel(c[f"{key}_re"] + 1j * c[f"{key}_im"], ref).max() < RTOL, key


def test_boundaries_octic_harmonic(lib, refs, points, args):
    P = args["P"]
    c = collect(lib, "balance_static_boundary", points)
    assert rel(c["P_boundary"], refs.static_boundary(*P)).max() < RTOL
    c = collect(lib, "balance_d_subdivision", points, args["omega"], args["tau"])
    for k, fn in zip(("P_boundary", "D_boundary"), refs.d_subdivision, strict=True):
        assert rel(c[k], fn(*P, args["omega"], args["tau"])).max() < RTOL, k
    c = collect(lib, "balance_octic_coefficients", points)
    for i, fn in enumerate(refs.alphas):
        assert rel(c[f"alpha_{i + 1}"], fn(*P)).max() < RTOL, i
    c = collect(lib, "balance_harmonic_terms", points, args["omega"])
    cr, sr = (fn(*P, args["omega"]) for fn in refs.harmonic)
    scale = np.hypot(cr, sr)
    assert rel(c["cos_omega_tau"], cr, scale).max() < RTOL
    assert rel(c["sin_omega_tau"], sr, scale).max() < RTOL


def test_crossing_direction_is_re_of_the_root_sensitivity(lib, refs, points, args):
    c = collect(lib, "balance_crossing_direction", points, args["omega"], args["tau"])
    ref = refs.root_sensitivity(*args["P"], 1j * args["omega"], args["tau"])
    assert rel(c["re_dlambda_dtau"] + 1j * c["im_dlambda_dtau"], ref).max() < RTOL


def test_cubic_and_hopf_coefficients(lib, refs, points, args):
    P = args["P"]
    tc, wc = args["tau"], args["omega"]
    c = collect(lib, "balance_cubic_coefficients", points, tc)
    for k, fn in refs.cubic.items():
        assert rel(c[k], fn(*P, tc)).max() < RTOL, k
    c = collect(lib, "balance_hopf_coefficients", points, wc, tc)
    g = refs.gamma(*P, wc, tc)
    d = refs.delta(*P, wc, tc)
    assert rel(c["re_gamma"] + 1j * c["im_gamma"], g).max() < RTOL
    assert rel(c["re_delta"] + 1j * c["im_delta"], d).max() < RTOL


def test_amplitude(lib, refs, args):
    rng = np.random.default_rng(3)
    n = 1000
    g, d = rng.uniform(0.1, 5, n), -rng.uniform(10, 1000, n)
    tc = rng.uniform(0.05, 0.3, n)
    tau = tc + rng.uniform(1e-4, 0.05, n)
    c = np.array([lib.call("balance_steady_amplitude", None, *v).values["rho"]
                  for v in zip(g, d, tau, tc, strict=True)])
    assert rel(c, refs.amplitude(g, d, tau, tc)).max() < RTOL
    below = lib.call("balance_steady_amplitude", None, 2.0, -300.0, 0.1, 0.11)
    assert below.name == "NO_SOLUTION"
    assert lib.call("balance_steady_amplitude", None, 2.0, 0.0, 0.12, 0.11).name == \
        "INVALID_ARGUMENT"


def test_torque_and_right_hand_sides(lib, refs, points, args):
    P = args["P"]
    x = args["states"]
    c = collect(lib, "balance_control_torque", points, x[0], args["vel"], args["moment"])
    assert rel(c["Q"], refs.torque(*P, x[0], args["vel"], args["moment"])).max() < RTOL
    c = collect(lib, "balance_rhs", points, x[0], x[1], x[2], args["vel"])
    ref = refs.rhs(*P, x[0], x[1], x[2], args["vel"])
    kt, mg, l, ja, kf = P[:5]
    # relative to the size of the terms of (3) (the sum cancels near equilibrium)
    terms = (kt * kf / (kt + kf) * np.abs(x[0]) + mg * l * np.abs(np.sin(x[0]))) / ja
    assert rel(c["phi_ddot"], ref, np.abs(ref) + terms).max() < RTOL
    c = collect(lib, "balance_scaled_rhs", points, x[0], x[1], x[2], x[3], args["tau"])
    ref = refs.scaled_rhs(*P, x[0], x[1], x[2], x[3], args["tau"])
    terms *= args["tau"] ** 2
    assert rel(c["x_ddot"], ref, np.abs(ref) + terms).max() < RTOL


def test_characteristic_on_the_imaginary_axis(lib, refs, points, args):
    w, tau = args["omega"], args["tau"]
    c = collect(lib, "balance_characteristic_on_axis", points, w, tau)
    lam = 1j * w
    value = refs.characteristic(*args["P"], lam, tau)
    d_omega = 1j * refs.d_lambda(*args["P"], lam, tau)  # d/d omega D(i omega) = i D'(i omega)
    d_tau = refs.d_tau(*args["P"], lam, tau)
    assert rel(c["value_re"] + 1j * c["value_im"], value).max() < RTOL
    assert rel(c["d_omega_re"] + 1j * c["d_omega_im"], d_omega).max() < RTOL
    assert rel(c["d_tau_re"] + 1j * c["d_tau_im"], d_tau).max() < RTOL


def test_zero_delay_polynomial(lib, refs, points, args):
    c = collect(lib, "balance_zero_delay_polynomial", points)
    P = args["P"]
    c0 = refs.characteristic(*P, 0.0, 0.0).real
    c1 = (refs.characteristic(*P, 1.0, 0.0) - refs.characteristic(*P, -1.0, 0.0)).real / 2
    assert rel(c["c_0"], c0).max() < RTOL
    assert rel(c["c_1"], c1).max() < RTOL
