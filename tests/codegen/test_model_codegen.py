"""Generated C and CasADi of every shipped model description (generated/<model>/).

For every model: the C compiles with the strict flags; every closed form agrees with the
lambdified SymPy quantities of derive.model_analysis at random parameter points (1e-12
relative); crossings, tau_c, omega_c, gamma and Delta of the C root solver agree with
derive.model_analysis.analyze_model (the same crossings); the CasADi functions agree with the
C; bad input gives statuses; ``analyze --model NAME --backend c|casadi`` gives the JSON of the
python path.
"""

from __future__ import annotations

import math
import subprocess
import sys
from dataclasses import replace

import numpy as np
import pytest
import sympy as sp
from codegen_helpers import MODEL_RTOL, model_points, model_references, pvec, rel_error

from derive import description
from derive.codegen.loader import STRICT_FLAGS, compiler, load_model, model_files
from derive.codegen.models import c_prefix
from derive.description import DescriptionError
from derive.model_analysis import analyze_model

MODELS = description.shipped_models()
N_RANDOM = 60  # random parameter points per model for the closed forms
N_HOPF = 6  # random parameter points per model for the root solver

#: status codes (the paper's enum, every model has the same values)
OK, INVALID_ARGUMENT, INVALID_PARAMETER, NO_CROSSING, BUFFER_TOO_SMALL = 0, 1, 2, 5, 6

#: measured maximum relative differences, printed at the end (pytest -s) for the report
MEASURED: dict[tuple[str, str], float] = {}


def record(model: str, what: str, err: float) -> float:
    MEASURED[(model, what)] = max(err, MEASURED.get((model, what), 0.0))
    return err


@pytest.fixture(scope="module", params=MODELS)
def model(request):
    desc = description.load(request.param)
    return desc, load_model(desc), model_references(desc)


def test_every_shipped_model_has_its_folder():
    from derive.codegen.generate import GENERATED_DIR

    for name in MODELS:
        sources, headers, _, abi = model_files(name)
        for f in (*sources, *headers, abi, f"{name}_casadi.py"):
            assert (GENERATED_DIR / name / f).is_file(), f


@pytest.mark.parametrize("name", MODELS)
def test_strict_compile(name, tmp_path):
    from derive.codegen.generate import GENERATED_DIR

    src = GENERATED_DIR / name
    sources, _, _, _ = model_files(name)
    main = tmp_path / "inc.c"
    main.write_text(f'#include "{name}.h"\nint main(void) {{ return {name.upper()}_OK; }}\n')
    res = subprocess.run([compiler(), *STRICT_FLAGS, "-I", str(src),
                          *[str(src / s) for s in sources], str(main), "-o",
                          str(tmp_path / "x"), "-lm"],
                         capture_output=True, text=True, check=False)
    assert res.returncode == 0 and res.stderr == "", res.stdout + res.stderr


def test_closed_forms_against_sympy(model):
    desc, lib, ref = model
    name = desc.name
    rng = np.random.default_rng(11)
    for p, A in model_points(desc, N_RANDOM, seed=5):
        pv = pvec(p)
        ev = ref.at(p, A)
        r = lib.call("derived_parameters", p, A=A)
        assert r.ok
        for k in ("a", "b", "F_r"):
            assert record(name, "derived", rel_error(r.values[k], ev(k))) \
                <= MODEL_RTOL
        cab, fr = float(ev("a") + ev("b")), float(ev("F_r"))
        r = lib.call("frequency_coefficients", p, A=A)
        got = np.array(list(r.values.values()))
        want = np.array([ev(f"frequency_coefficient_{i}", cab, fr)
                         for i in range(len(got))], dtype=float)
        assert record(name, "frequency coefficients", rel_error(got, want)) <= MODEL_RTOL
        w, tau = rng.uniform(0.5, 8.0), rng.uniform(0.03, 0.4)
        r = lib.call("elimination_coefficients", p, w, A=A)
        got = np.array(list(r.values.values()))
        want = np.array([f(*pv, A, w, cab, fr) for f in ref.e1_coefficients], dtype=float)
        assert record(name, "E1 coefficients", rel_error(got, want)) <= MODEL_RTOL
        lam = complex(rng.uniform(-2, 2), rng.uniform(-10, 10))
        r = lib.call("characteristic_function", p, tau, lam.real, lam.imag, A=A)
        v = r.values
        for key, f in (("value", ev("characteristic", lam, tau)),
                       ("d_lambda", ref.d_lambda(*pv, A, lam, tau)),
                       ("d_tau", ref.d_tau(*pv, A, lam, tau))):
            got = complex(v[f"{key}_re"], v[f"{key}_im"])
            assert record(name, "characteristic", rel_error(got, f)) <= MODEL_RTOL, key
        r = lib.call("characteristic_on_axis", p, w, tau, A=A)
        v = r.values
        h = ref.on_axis(*pv, A, w, tau)
        for key, f in zip(("value", "d_omega", "d_tau"), h, strict=True):
            got = complex(v[f"{key}_re"], v[f"{key}_im"])
            assert record(name, "on axis", rel_error(got, f)) <= MODEL_RTOL, key
        r = lib.call("root_sensitivity", p, tau, lam.real, lam.imag, A=A)
        got = complex(r.values["re_dlambda_dtau"], r.values["im_dlambda_dtau"])
        assert record(name, "root sensitivity",
                      rel_error(got, ev("root_sensitivity", lam, tau))) <= MODEL_RTOL
        r = lib.call("zero_delay_polynomial", p, A=A)
        for key, f in zip(("c_2", "c_1", "c_0"), ref.zero_delay(*pv, A), strict=True):
            assert record(name, "zero delay", rel_error(r.values[key], f)) <= MODEL_RTOL
        r = lib.call("static_boundary", p, A=A)
        assert record(name, "static boundary",
                      rel_error(r.values["P_static"], ev("static_boundary_P"))) <= MODEL_RTOL
        r = lib.call("d_subdivision", p, w, tau, A=A)
        for key, q in (("P_boundary", "d_subdivision_P"), ("D_boundary", "d_subdivision_D")):
            assert record(name, "D-subdivision",
                          rel_error(r.values[key], ev(q, w, tau))) <= MODEL_RTOL, key
        # gamma, Delta at (omega_c, tau_c) near the model's Hopf points
        wc, tc = rng.uniform(2.0, 4.5), rng.uniform(0.05, 0.25)
        for fn, keys in (("hopf_coefficients", ("gamma", "Delta")),
                         ("hopf_coefficients_direct", ("gamma_direct", "Delta_direct"))):
            r = lib.call(fn, p, wc, tc, A=A)
            assert r.ok
            g = complex(r.values["re_gamma"], r.values["im_gamma"])
            d = complex(r.values["re_delta"], r.values["im_delta"])
            assert record(name, fn, rel_error(g, ev(keys[0], wc, tc))) <= MODEL_RTOL
            assert record(name, fn, rel_error(d, ev(keys[1], wc, tc))) <= MODEL_RTOL


def test_scaled_rhs_against_sympy(model):
    desc, lib, ref = model
    rng = np.random.default_rng(3)
    states = lib.abi.STATES
    for p, A in model_points(desc, N_RANDOM, seed=9):
        xs = [rng.uniform(-0.3, 0.3) if s[0] == "x" else rng.uniform(-0.5, 0.5) for s in states]
        tau = rng.uniform(0.03, 0.4)
        got = lib.scaled_rhs(p, A, *xs, tau)
        want = ref.at(p, A)("scaled_rhs", *xs, tau)
        assert record(desc.name, "scaled_rhs", rel_error(got, want)) <= MODEL_RTOL


def test_root_solver_against_analyze_model(model):
    desc, lib, _ = model
    points = [(p, A) for p, A in model_points(desc, N_HOPF, seed=21)]
    defaults = description.load(desc.name).default_values()
    from derive.parameters import PhysicalParameters

    base = PhysicalParameters(**{k: v for k, v in defaults.items() if k != "A"})
    points.insert(0, (base, defaults.get("A", 0.0)))
    n_hopf = 0
    for p, A in points:
        tau_max = 1.5
        py = analyze_model(desc, p, A, tau_max)
        st, xs = lib.crossings(p, tau_max, A=A)
        assert st == OK
        assert len(xs) == len(py.crossings), (p, xs, py.crossings)
        for a, b in zip(xs, py.crossings, strict=True):
            assert record(desc.name, "crossing tau", rel_error(a["tau"], b.tau)) <= 1e-10
            assert record(desc.name, "crossing omega", rel_error(a["omega"], b.omega)) <= 1e-10
            assert a["direction"] == b.direction and a["branch"] == b.branch
        assert lib.unstable_roots_at_zero_delay(p, A) == py.unstable_roots_at_zero_delay
        st, h = lib.hopf_point(p, tau_max, A=A)
        if py.tau_c is None:
            assert st == NO_CROSSING
            continue
        n_hopf += 1
        assert st == OK
        assert record(desc.name, "tau_c", rel_error(h["tau_c"], py.tau_c)) <= 1e-10
        assert record(desc.name, "omega_c", rel_error(h["omega_c"], py.omega_c)) <= 1e-10
        for key, val in (("gamma", py.gamma), ("delta", py.delta),
                         ("gamma_direct", py.gamma_direct), ("delta_direct", py.delta_direct)):
            got = complex(h[f"re_{key}"], h[f"im_{key}"])
            assert record(desc.name, f"hopf {key}", rel_error(got, val)) <= 1e-9, key
        assert h["supercritical"] == (py.delta.real < 0)
    assert n_hopf >= 1


def test_casadi_against_c(model):
    from derive.codegen.casadi_backend import model_functions

    desc, lib, _ = model
    cf = model_functions(desc)
    rng = np.random.default_rng(4)
    for p, A in model_points(desc, 10, seed=13):
        w, tau = rng.uniform(0.5, 8.0), rng.uniform(0.03, 0.4)
        lam = (rng.uniform(-2, 2), rng.uniform(-10, 10))
        states = [rng.uniform(-0.3, 0.3) for _ in lib.abi.STATES]
        cases = [("derived_parameters", ()), ("frequency_coefficients", ()),
                 ("elimination_coefficients", (w,)), ("characteristic_function", (tau, *lam)),
                 ("characteristic_on_axis", (w, tau)), ("root_sensitivity", (tau, *lam)),
                 ("zero_delay_polynomial", ()), ("static_boundary", ()),
                 ("d_subdivision", (w, tau)), ("hopf_coefficients", (3.0, 0.1)),
                 ("hopf_coefficients_direct", (3.0, 0.1)), ("scaled_rhs", (*states, tau))]
        for fn, args in cases:
            r = lib.call(fn, p, *args, A=A)
            assert r.ok, fn
            got = np.array(cf.call(fn, p, A, *args))
            assert record(desc.name, "casadi vs C", rel_error(got, np.array(
                list(r.values.values())))) <= MODEL_RTOL, fn
        n0, xs, hopf = cf.hopf_analysis(p, A, 1.5)
        st, rows = lib.crossings(p, 1.5, A=A)
        assert n0 == lib.unstable_roots_at_zero_delay(p, A)
        assert len(xs) == len(rows)
        for a, b in zip(xs, rows, strict=True):
            assert rel_error(a["tau"], b["tau"]) <= 1e-12 and a["direction"] == b["direction"]
        st, h = lib.hopf_point(p, 1.5, A=A)
        assert (hopf is None) == (st == NO_CROSSING)
        if hopf is not None:
            for k in ("tau_c", "omega_c", "re_gamma", "im_gamma", "re_delta", "im_delta"):
                assert record(desc.name, "casadi vs C hopf", rel_error(hopf[k], h[k])) <= 1e-10


def test_casadi_scaled_rhs_signature(model):
    from derive.codegen.casadi_backend import model_functions
    from derive.model_analysis import model_quantities

    desc, lib, _ = model
    f = model_functions(desc).function("scaled_rhs")
    # generalised.quantities gives scaled_rhs the arguments (*generalised.states(desc), tau)
    states = [s.name for s in model_quantities(desc)["scaled_rhs"].args[:-1]]
    assert [f.name_in(i) for i in range(f.n_in())] == ["p", "A", *states, "tau"]
    assert f.size1_in(0) == 9 and [f.name_out(i) for i in range(f.n_out())] == ["x_ddot"]
    assert tuple(states) == lib.abi.STATES


def test_bad_input_gives_statuses(model):
    import ctypes

    desc, lib, _ = model
    from derive.parameters import POINT_M

    A = 0.1 if desc.neutral else 0.0
    good = list(pvec(POINT_M))
    assert lib.check_parameters(good, A) == OK
    for i, bad in ((0, math.nan), (3, 0.0), (3, -1.0), (8, 0.0), (1, math.inf), (4, -1.0)):
        vals = list(good)
        vals[i] = bad
        assert lib.check_parameters(vals, A) == INVALID_PARAMETER
        assert lib.hopf_point(vals, 1.0, A=A)[0] == INVALID_PARAMETER
        assert lib.call("hopf_coefficients", vals, 3.0, 0.1, A=A).status == INVALID_PARAMETER
        assert lib.call("scaled_rhs", vals, *[0.0] * len(lib.abi.STATES), 0.1,
                        A=A).status == INVALID_PARAMETER
    if desc.neutral:
        for a in (1.0, -1.5, math.nan):
            assert lib.check_parameters(good, a) == INVALID_PARAMETER
            assert lib.crossings(good, 1.0, A=a)[0] == INVALID_PARAMETER
    for args in ((math.nan, 0.1), (3.0, -0.1), (-3.0, 0.1), (3.0, math.inf)):
        assert lib.call("hopf_coefficients", good, *args, A=A).status == INVALID_ARGUMENT
    assert lib.call("characteristic_function", good, 0.0, 0.0, 1.0, A=A).status \
        == INVALID_ARGUMENT
    assert lib.call("scaled_rhs", good, *[math.nan] * len(lib.abi.STATES), 0.1,
                    A=A).status == INVALID_ARGUMENT
    for tau_max in (math.nan, 0.0, -1.0, math.inf):
        assert lib.crossings(good, tau_max, A=A)[0] == INVALID_ARGUMENT
        assert lib.hopf_point(good, tau_max, A=A)[0] == INVALID_ARGUMENT
    assert lib.hopf_point(good, 1e-3, A=A)[0] == NO_CROSSING
    # NULL pointers
    pre = lib.prefix
    pp = ctypes.byref(lib.params(good, A))
    assert getattr(lib.lib, f"{pre}_hopf_point")(None, 1.0, None) == INVALID_ARGUMENT
    assert getattr(lib.lib, f"{pre}_hopf_point")(pp, 1.0, None) == INVALID_ARGUMENT
    assert getattr(lib.lib, f"{pre}_crossings")(pp, 1.0, None, 0, None) == INVALID_ARGUMENT
    assert getattr(lib.lib, f"{pre}_frequency_coefficients")(pp, None) == INVALID_ARGUMENT
    assert getattr(lib.lib, f"{pre}_check_parameters")(None) == INVALID_ARGUMENT
    n = ctypes.c_int(0)
    assert getattr(lib.lib, f"{pre}_crossings")(pp, 5.0, None, 0, ctypes.byref(n)) \
        == BUFFER_TOO_SMALL and n.value > 0
    assert lib._fn("status_message")(99) == b"unknown status"


@pytest.mark.parametrize("backend", ["c", "casadi"])
@pytest.mark.parametrize("name", ["delays_2_3_3", "paper_acceleration"])
def test_cli_backend_matches_python(name, backend):
    def run(*extra):
        res = subprocess.run([sys.executable, "-m", "derive", "analyze", "--model", name,
                              "--json", *extra], capture_output=True, text=True, check=False)
        assert res.returncode == 0, res.stderr
        import json

        return json.loads(res.stdout)

    py, got = run(), run("--backend", backend)
    assert got["backend"] == backend and got["model"] == name
    assert set(py) <= set(got)
    assert len(got["crossings"]) == len(py["crossings"])
    for k in ("tau_c", "omega_c", "re_gamma", "im_gamma", "re_delta", "im_delta"):
        assert rel_error(got[k], py[k]) <= 1e-10, k
    for k in ("criticality", "stable_at_zero_delay", "unstable_roots_at_zero_delay", "message"):
        assert got[k] == py[k], k


def test_model_names_must_be_c_identifiers():
    base = description.load("paper")
    for bad in ("1abc", "has-dash", "c", "casadi", "int", "balance", "x" * 41, "a b"):
        with pytest.raises(DescriptionError, match="C identifier"):
            c_prefix(replace(base, name=bad))
    assert c_prefix(replace(base, name="My_model2")) == "My_model2"


def test_complex_lowering_matches_sympy():
    from derive.codegen.codegen_util import ComplexLowering

    x, y = sp.symbols("x y", real=True)
    e = (x + sp.I * y) ** 3 * sp.exp(sp.I * x * y) / (2 + sp.I * x) ** 2 - sp.I * x / (y - sp.I)
    low = ComplexLowering("z")
    re, im = low.split(e)
    f = sp.lambdify((x, y), e)
    g = sp.lambdify((x, y), (low.resolve(re), low.resolve(im)))
    for xv, yv in ((0.3, -1.2), (2.0, 0.7), (-1.1, 3.3)):
        a, b = g(xv, yv)
        assert abs(complex(a, b) - f(xv, yv)) <= 1e-14 * abs(f(xv, yv))


def test_report_measured_accuracies():
    """Not a check: prints the measured maxima (run with -s) after the tests above."""
    for (m, what), err in sorted(MEASURED.items()):
        print(f"{m:20s} {what:28s} {err:.2e}")


def test_paper_description_library_equals_the_papers_library():
    """generated/paper/ (built from the description) and generated/c/ (built from the paper's
    own stages (8)-(19), (33)) give the same tau_c, omega_c, gamma and Delta."""
    from derive.codegen.loader import load

    paper = load()
    lib = load_model(description.load("paper"))
    n = 0
    for p, _ in model_points(description.load("paper"), 40, seed=21):
        st_a, a = paper.hopf_point(p, 1.5)
        st_b, b = lib.hopf_point(p, 1.5)
        assert st_a == st_b
        if st_a != OK:
            continue
        n += 1
        for k in ("tau_c", "omega_c", "re_gamma", "im_gamma", "re_delta", "im_delta"):
            assert rel_error(a[k], b[k]) <= 1e-12, (k, a[k], b[k])
    assert n >= 20
