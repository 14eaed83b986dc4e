"""Generated CasADi functions vs the generated C (1000 random points, 1e-12 relative), CasADi's
own C code generation of the right-hand sides and Jacobians vs the jinja C, and the casadi
backend of ``analyze`` vs the C one."""

from __future__ import annotations

import shutil
import subprocess

import casadi as ca
import numpy as np
import pytest
from codegen_helpers import pvec, random_parameters

from derive.codegen import casadi_backend as CB
from derive.codegen.loader import compiler

RTOL = 1e-12


@pytest.fixture(scope="module")
def data(points):
    rng = np.random.default_rng(17)
    n = len(points)
    return {
        "p": np.array([pvec(p) for p in points]), "points": points,
        "tau": rng.uniform(0.05, 0.5, n), "omega": rng.uniform(0.5, 10.0, n),
        "lre": rng.uniform(-2.0, 2.0, n), "lim": rng.uniform(-10.0, 10.0, n),
        "x": rng.uniform(-0.3, 0.3, (4, n)), "v": rng.uniform(-2.0, 2.0, n),
        "m": rng.uniform(-50, 50, n),
    }


def casadi_map(name, p, *args):
    f = CB.function(name)
    n = p.shape[0]
    ins = ([p.T] if f.name_in(0) == "p" else []) + [np.asarray(a)[None, :] for a in args]
    out = f.map(n)(*ins)
    out = out if isinstance(out, tuple) else (out,)
    return {f.name_out(i): np.array(o) for i, o in enumerate(out)}


def c_rows(lib, name, points, *args):
    rows = [lib.call(name, pt, *[float(a[i]) for a in args]) for i, pt in enumerate(points)]
    assert all(r.ok for r in rows), name
    return {k: np.array([r.values[k] for r in rows]) for k in rows[0].values}


def close(a, b, scale=None):
    a, b = np.ravel(a), np.ravel(b)
    s = np.abs(b) if scale is None else np.ravel(scale)
    return float(np.max(np.abs(a - b) / np.maximum(s, 1e-300)))


CASES = [
    ("balance_derived_parameters", "derived_parameters", ()),
    ("balance_static_boundary", "static_boundary", ()),
    ("balance_d_subdivision", "d_subdivision", ("omega", "tau")),
    ("balance_octic_coefficients", "octic_coefficients", ()),
    ("balance_harmonic_terms", "harmonic_terms", ("omega",)),
    ("balance_crossing_direction", "crossing_direction", ("omega", "tau")),
    ("balance_cubic_coefficients", "cubic_coefficients", ("tau",)),
    ("balance_hopf_coefficients", "hopf_coefficients", ("omega", "tau")),
    ("balance_characteristic_function", "characteristic_function", ("tau", "lre", "lim")),
]


@pytest.mark.parametrize("c_name,ca_name,arg_keys", CASES)
def test_casadi_matches_c(lib, data, c_name, ca_name, arg_keys):
    args = [data[k] for k in arg_keys]
    c = c_rows(lib, c_name, data["points"], *args)
    k = casadi_map(ca_name, data["p"], *args)
    assert set(c) == set(k)
    for name in c:
        partner = name[:-3] + ("_im" if name.endswith("_re") else "_re")
        scale = np.hypot(c[name], c[partner]) if partner in c else None
        assert close(k[name], c[name], scale) < RTOL, name


def test_torque_and_rhs_jacobians_casadi_ad_vs_sympy_c(lib, data):
    x, v = data["x"], data["v"]
    c = c_rows(lib, "balance_control_torque", data["points"], x[0], v, data["m"])
    k = casadi_map("control_torque", data["p"], x[0], v, data["m"])
    assert close(k["Q"], c["Q"]) < RTOL
    c = c_rows(lib, "balance_rhs_jacobian", data["points"], x[0], x[1], x[2], v)
    k = casadi_map("rhs_jacobian", data["p"], x[0], x[1], x[2], v)
    jac = np.array(k["jacobian"]).reshape(len(data["points"]), 4).T
    names = ("d_phi", "d_phi_tau3", "d_phi_tau1", "d_dphi_tau2")
    for i, n in enumerate(names):
        assert close(jac[i], c[n], np.abs(c[n]) + 1.0) < RTOL, n
    c = c_rows(lib, "balance_scaled_rhs_jacobian", data["points"], x[0], x[1], x[2], x[3],
               data["tau"])
    k = casadi_map("scaled_rhs_jacobian", data["p"], x[0], x[1], x[2], x[3], data["tau"])
    jac = np.array(k["jacobian"]).reshape(len(data["points"]), 5).T
    for i, n in enumerate(("d_x_0", "d_x_1", "d_x_2", "d_v_2", "d_tau")):
        assert close(jac[i], c[n], np.abs(c[n]) + 1e-3) < RTOL, n


@pytest.mark.skipif(shutil.which(compiler()) is None, reason="no C compiler")
@pytest.mark.parametrize("name,nstates", [("scaled_rhs_jacobian", 5), ("rhs_jacobian", 4)])
def test_casadi_codegen_vs_jinja_c(lib, data, tmp_path, name, nstates):
    f = CB.function(name)
    src = tmp_path / f"{name}.c"
    gen = ca.CodeGenerator(f"{name}.c", {"with_header": False})
    gen.add(f)
    gen.generate(str(tmp_path) + "/")
    so = tmp_path / f"{name}.so"
    res = subprocess.run([compiler(), "-O2", "-fPIC", "-shared", str(src), "-o", str(so),
                          "-lm"], capture_output=True, text=True, check=False)
    assert res.returncode == 0, res.stderr
    ext = ca.external(name, str(so))
    x, v, tau = data["x"], data["v"], data["tau"]
    states = [x[0], x[1], x[2], x[3], tau] if nstates == 5 else [x[0], x[1], x[2], v]
    value, jac = ext.map(len(data["points"]))(data["p"].T, *[s[None, :] for s in states])
    jac = np.array(jac).reshape(len(data["points"]), nstates).T
    c_name = f"balance_{name}"
    c = c_rows(lib, c_name, data["points"], *states)
    value_name = "x_ddot" if nstates == 5 else "phi_ddot"
    assert close(np.array(value).ravel(), c[value_name], np.abs(c[value_name]) + 1e-3) < RTOL
    names = [k for k in c if k.startswith("d_")]
    for i, n in enumerate(names):
        assert close(jac[i], c[n], np.abs(c[n]) + 1e-3) < RTOL, n


def test_amplitude_casadi_vs_c(lib):
    k = CB.call("steady_amplitude", 2.3, -360.0, 0.12, 0.1127)
    c = lib.call("balance_steady_amplitude", None, 2.3, -360.0, 0.12, 0.1127)
    assert abs(k[0] / c.values["rho"] - 1) < RTOL


def test_casadi_backend_vs_c_backend():
    from derive.codegen.cli import analyze_with_backend

    for p in random_parameters(40, seed=99):
        a = analyze_with_backend(p, "c", tau_max=3.0)
        b = analyze_with_backend(p, "casadi", tau_max=3.0)
        assert len(a["crossings"]) == len(b["crossings"])
        assert a["stable_at_zero_delay"] == b["stable_at_zero_delay"]
        if a["tau_c"] is None:
            assert b["tau_c"] is None
            continue
        for key in ("tau_c", "omega_c"):
            assert b[key] == pytest.approx(a[key], rel=1e-9)
        for key in ("re_gamma", "im_gamma", "re_delta", "im_delta"):
            assert b[key] == pytest.approx(a[key], rel=1e-8)
        assert a["criticality"] == b["criticality"]
