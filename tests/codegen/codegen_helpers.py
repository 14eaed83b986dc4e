"""Helpers of the code-generation tests: the shipped models, random points, the compiled
libraries and the lambdified SymPy references.

A module with a unique name (not ``conftest``), so that test files can import it whatever
other conftest.py files the suite has.  The references are the model's derived quantities
(:func:`derive.cache.model_quantities`) lambdified here, not through the backends.
"""

from __future__ import annotations

import shutil
import subprocess
from collections.abc import Callable, Sequence
from functools import cache
from pathlib import Path

import numpy as np
import sympy as sp

from derive import symbols as S
from derive.backends.build import STRICT_FLAGS, compiler
from derive.cache import model_quantities
from derive.models import ModelDescription, load, shipped_models
from derive.models.description import A_gain
from derive.parameters import PhysicalParameters

#: every shipped model description: the same tuple as ``MODELS`` of tests/conftest.py (that
#: module cannot be imported by name from here: pytest keeps only the last conftest loaded)
MODELS = shipped_models()
#: the repository (generated/, examples/, derive/)
ROOT = Path(__file__).resolve().parents[2]
GENERATED = ROOT / "generated"
HAVE_CC = shutil.which(compiler()) is not None
#: parameter arguments of every reference: the nine physical parameters, then A
ARGS = (*S.PHYSICAL, A_gain)

#: the closed forms of every model's C library (and CasADi module), in header order
CLOSED_FORMS = (
    "derived_parameters", "frequency_coefficients", "elimination_coefficients",
    "delay_coefficients", "axis_polynomials", "characteristic_function",
    "characteristic_on_axis", "root_sensitivity",
    "zero_delay_polynomial", "static_boundary", "d_subdivision", "hopf_coefficients",
    "hopf_coefficients_direct", "steady_amplitude", "delta_split", "alpha_bautin",
    "control_torque", "foot_moment",
    "plant_acceleration", "rhs", "rhs_jacobian", "scaled_rhs", "scaled_rhs_jacobian")
#: the runtime wiring of every model's C library
SOLVERS = ("frequency_roots", "unstable_roots_at_zero_delay", "crossings", "critical_delay",
           "hopf_point", "unstable_root_count", "unstable_root_count_batch",
           "hopf_point_batch")
#: every public function of a model's header, without the prefix
PUBLIC_API = ("check_parameters", *CLOSED_FORMS, "model", *SOLVERS)

#: ranges of the random physical parameters (around the paper's point M)
PARAM_RANGES = {
    "kt": (300.0, 650.0), "mg": (400.0, 900.0), "l": (0.8, 1.2), "JA": (40.0, 90.0),
    "kf": (100.0, 6000.0), "F": (0.002, 0.02), "P": (5.0, 25.0), "D": (1.0, 6.0),
    "alpha": (5.0, 50.0),
}
#: range of the acceleration gain A of a neutral model (|A| < 1 is required)
A_RANGE = (-0.4, 0.4)


def random_parameters(n: int, seed: int) -> list[PhysicalParameters]:
    rng = np.random.default_rng(seed)
    cols = {k: rng.uniform(lo, hi, n) for k, (lo, hi) in PARAM_RANGES.items()}
    return [PhysicalParameters(**{k: float(v[i]) for k, v in cols.items()}) for i in range(n)]


def random_points(desc: ModelDescription, n: int, seed: int
                  ) -> list[tuple[PhysicalParameters, float]]:
    """n random (parameters, acceleration gain A): A = 0 without an acceleration channel."""
    rng = np.random.default_rng(seed + 1)
    accel = rng.uniform(*A_RANGE, n) if desc.neutral else np.zeros(n)
    return list(zip(random_parameters(n, seed), (float(a) for a in accel), strict=True))


def default_point(desc: ModelDescription) -> tuple[PhysicalParameters, float]:
    """The description's default parameters and acceleration gain (read from its TOML)."""
    d = desc.default_values()
    return PhysicalParameters(**{k: v for k, v in d.items() if k != "A"}), d.get("A", 0.0)


def pvec(p: PhysicalParameters) -> list[float]:
    """The nine physical parameters in struct order (k_t, mg, l, J_A, k_f, F, P, D, alpha)."""
    return [p.kt, p.mg, p.l, p.JA, p.kf, p.F, p.P, p.D, p.alpha]


def rel_error(got: object, want: object) -> float:
    """Normwise relative difference max |got - want| / max |want| (scalars, complex, arrays)."""
    g = np.ravel(np.asarray(got, dtype=complex))
    w = np.ravel(np.asarray(want, dtype=complex))
    return float(np.max(np.abs(g - w)) / max(float(np.max(np.abs(w))), 1e-300))


# --- the libraries under test ---------------------------------------------------------------
@cache
def library(name: str):  # noqa: ANN201 - a derive.backends.c.ModelLibrary
    """The C library of a shipped model (the c backend's, built once per content hash)."""
    from derive.backends import get_backend

    return get_backend("c", load(name)).lib


@cache
def casadi_function(name: str, function: str):  # noqa: ANN201 - a casadi.Function
    """A generated CasADi builder's function of a shipped model (built once)."""
    from derive.backends import get_backend

    return get_backend("casadi", load(name)).function(function)


def compile_c(sources: Sequence[Path | str], includes: Sequence[Path | str], out: Path,
              flags: Sequence[str] = STRICT_FLAGS, compiler_cmd: str | None = None,
              extra: Sequence[str] = ()) -> subprocess.CompletedProcess:
    """Compile and link ``sources`` with ``-I`` each of ``includes``, libm only."""
    cmd = [compiler_cmd or compiler(), *flags, *extra, *(f"-I{d}" for d in includes),
           *map(str, sources), "-o", str(out), "-lm"]
    res = subprocess.run(cmd, capture_output=True, text=True, check=False)
    res.args = cmd
    return res


# --- lambdified SymPy references --------------------------------------------------------------
class References:
    """The derived quantities of one model lambdified (numpy, vectorised over points), and the
    generated functions' outputs computed from them, in the outputs' order of the ABI.

    Every reference takes ``P``, an (n, 10) array of the physical parameters and A, and the
    function's scalar arguments as arrays of n values; it returns an (n, outputs) array.
    """

    def __init__(self, desc: ModelDescription) -> None:
        self.desc = desc
        self.q = model_quantities(desc)
        self._fns: dict[str, Callable] = {}

    def fn(self, key: str, expr: sp.Expr | None = None, args: tuple | None = None) -> Callable:
        """numpy f(P columns..., *args) of a quantity (or of ``expr`` in ``args``)."""
        if key not in self._fns:
            q = self.q.get(key)
            e = q.expr if expr is None else expr
            a = q.args if args is None else args
            self._fns[key] = sp.lambdify((*ARGS, *a), e, modules="numpy", cse=True)
        return self._fns[key]

    def ev(self, key: str, P: np.ndarray, *args: np.ndarray, expr: sp.Expr | None = None,
           qargs: tuple | None = None) -> np.ndarray:
        with np.errstate(all="ignore"):
            out = self.fn(key, expr, qargs)(*P.T, *args)
        return np.broadcast_to(np.asarray(out), (len(P),))

    def _grouped(self, P: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return self.ev("a", P) + self.ev("b", P), self.ev("F_r", P)

    @staticmethod
    def _split(*zs: np.ndarray) -> np.ndarray:
        return np.column_stack([part for z in zs for part in (np.real(z), np.imag(z))])

    def outputs(self, function: str, P: np.ndarray, args: list[np.ndarray]) -> np.ndarray:
        """The reference values of generated function ``function`` (name without prefix)."""
        q = self.q
        ev = self.ev
        if function == "derived_parameters":
            return np.column_stack([ev(k, P) for k in ("a", "b", "r_0", "F_r")])
        if function == "frequency_coefficients":
            deg = int(q["frequency_degree"].expr)
            g = self._grouped(P)
            return np.column_stack([ev(f"frequency_coefficient_{i}", P, *g)
                                    for i in range(deg + 1)])
        if function == "elimination_coefficients":
            deg = int(q["elimination_degree"].expr)
            g = self._grouped(P)
            return np.column_stack([ev(f"elimination_coefficient_{i}", P, args[0], *g)
                                    for i in range(deg + 1)])
        if function == "delay_coefficients":
            # independent of the delay polynomial's construction from the channels: D(lambda)
            # with e^{-lambda tau} = z, the coefficients of z^n at lambda = i omega
            z = sp.Symbol("z")
            d = sp.expand(q["characteristic"].expr.subs(S.tau, sp.log(1 / z) / S.lam))
            poly = sp.Poly(d, z)
            n_max = int(q["delay_degree"].expr)
            assert poly.degree() <= n_max
            return self._split(*(
                ev(f"delay_reference_{n}", P, 1j * args[0],
                   expr=poly.coeff_monomial(z**n), qargs=(S.lam,))
                for n in range(n_max + 1)))
        if function == "axis_polynomials":
            g = self._grouped(P)
            return np.column_stack([ev(f"axis_{k}", P, args[1], args[0], *g)
                                    for k in ("R0", "R1", "I0", "I1")])
        if function == "characteristic_function":
            tau, lam = args[0], args[1] + 1j * args[2]
            return self._split(*(ev(k, P, lam, tau) for k in (
                "characteristic", "characteristic_d_lambda", "characteristic_d_tau")))
        if function == "characteristic_on_axis":
            lam, tau = 1j * args[0], args[1]
            d, d_lam, d_tau = (ev(k, P, lam, tau) for k in (
                "characteristic", "characteristic_d_lambda", "characteristic_d_tau"))
            return self._split(d, 1j * d_lam, d_tau)  # d/d omega D(i omega) = i dD/dlambda
        if function == "root_sensitivity":
            return self._split(ev("root_sensitivity", P, args[1] + 1j * args[2], args[0]))
        if function == "zero_delay_polynomial":
            return np.column_stack([ev(f"zero_delay_c{k}", P) for k in (2, 1, 0)])
        if function == "static_boundary":
            return ev("static_boundary_P", P)[:, None]
        if function == "d_subdivision":
            return np.column_stack([ev(f"d_subdivision_{k}", P, *args) for k in "PD"])
        if function == "hopf_coefficients":
            rdot = ev("secular_rdot", P, *args)
            return self._split(-ev("secular_mu", P, *args) / rdot,
                               -ev("secular_cubic", P, *args) / rdot)
        if function == "hopf_coefficients_direct":
            w, t = args
            sens = ev("root_sensitivity", P, 1j * w, t)
            return self._split(1j * w + t * sens,
                               ev("resonant_cubic", P, *args)
                               / ev("projection_denominator", P, *args))
        if function == "steady_amplitude":
            return ev("amplitude", P, *args)[:, None]
        if function == "delta_split":
            rdot = ev("secular_rdot", P, *args)
            return self._split(-ev("secular_cubic_geometric", P, *args) / rdot,
                               -ev("secular_cubic_saturation", P, *args) / rdot)
        if function == "alpha_bautin":  # the torque limit where A + B/alpha^2 = 0
            a, b = args
            return np.sqrt(-b / a)[:, None]
        if function in ("control_torque", "foot_moment", "plant_acceleration", "rhs",
                        "scaled_rhs"):
            return ev(function, P, *args)[:, None]
        if function in ("rhs_jacobian", "scaled_rhs_jacobian"):
            base = function.removesuffix("_jacobian")
            value = q[base]
            cols = [ev(base, P, *args)]
            for a in value.args:
                cols.append(ev(f"d {base}/d {a}", P, *args, expr=sp.diff(value.expr, a),
                               qargs=value.args))
            return np.column_stack(cols)
        raise KeyError(f"no reference for {function}")


@cache
def references(name: str) -> References:
    return References(load(name))


# --- agreement of two analyses (derive.analysis.analyze(...).to_json()) --------------------
#: relative differences of a generated backend from the python backend (measured maxima over
#: every shipped model, both generated backends, the defaults and 8 random points each, in
#: the comments; tests/codegen/test_backends_agree.py)
RTOL_DELAY = 6e-15  # tau, omega of every crossing, tau_c, omega_c, f_c, intervals: 1.3e-15
RTOL_GAMMA = 2e-14  # |gamma - gamma_python| / |gamma_python|, both routes: 1.7e-15
RTOL_DELTA = 1.5e-14  # the same for Delta, both routes: 1.5e-15
RTOL_AMPLITUDE = 1e-14  # amplitude coefficient of (36): 2.0e-15

#: measured maxima of the agreement checks: what -> relative difference
AGREEMENT: dict[str, float] = {}


def record(what: str, got: float, want: float) -> float:
    err = abs(got - want) / abs(want)
    AGREEMENT[what] = max(err, AGREEMENT.get(what, 0.0))
    return err


def assert_same_analysis(label: str, got: dict, ref: dict) -> None:
    """Two analyses' JSON agree: the same keys, discrete results and messages, the numbers
    within the tolerances above."""
    assert set(got) == set(ref), label
    assert got["model"] == ref["model"] and got["params"] == ref["params"], label
    for k in ("stable_at_zero_delay", "unstable_roots_at_zero_delay", "criticality",
              "on_static_boundary", "message", "tau_max"):
        assert got[k] == ref[k], (label, k, got[k], ref[k])
    assert len(got["crossings"]) == len(ref["crossings"]), (label, got["crossings"],
                                                            ref["crossings"])
    for x, y in zip(got["crossings"], ref["crossings"], strict=True):
        assert (x["direction"], x["branch"]) == (y["direction"], y["branch"]), label
        assert record("crossing tau", x["tau"], y["tau"]) <= RTOL_DELAY, label
        assert record("crossing omega", x["omega"], y["omega"]) <= RTOL_DELAY, label
    assert len(got["stable_intervals"]) == len(ref["stable_intervals"]), label
    for x, y in zip(got["stable_intervals"], ref["stable_intervals"], strict=True):
        for u, v in zip(x, y, strict=True):
            if v is None or v == 0:
                assert u == v, label
            else:
                assert record("stable interval end", u, v) <= RTOL_DELAY, label
    if ref["tau_c"] is None:
        assert all(got[k] is None for k in ("tau_c", "omega_c", "re_gamma", "re_delta")), label
        return
    for k in ("tau_c", "omega_c", "freq_hz"):
        assert record(k, got[k], ref[k]) <= RTOL_DELAY, (label, k)
    for z, tol in (("gamma", RTOL_GAMMA), ("delta", RTOL_DELTA), ("gamma_direct", RTOL_GAMMA),
                   ("delta_direct", RTOL_DELTA)):
        g = complex(got[f"re_{z}"], got[f"im_{z}"])
        r = complex(ref[f"re_{z}"], ref[f"im_{z}"])
        assert record(z, g, r) <= tol, (label, z, g, r)
    if ref["amplitude_coefficient"] is None:
        assert got["amplitude_coefficient"] is None, label
    else:
        assert record("amplitude coefficient", got["amplitude_coefficient"],
                      ref["amplitude_coefficient"]) <= RTOL_AMPLITUDE, label
