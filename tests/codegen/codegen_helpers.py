"""Helpers of the code-generation tests (random points, lambdified SymPy references).

A module with a unique name, so that test files can import it whatever other conftest.py
files the suite has."""

from __future__ import annotations

import numpy as np

from derive.parameters import PhysicalParameters

#: ranges of the random physical parameter points (around the paper's point M)
PARAM_RANGES = {
    "kt": (300.0, 650.0), "mg": (400.0, 900.0), "l": (0.8, 1.2), "JA": (40.0, 90.0),
    "kf": (100.0, 6000.0), "F": (0.002, 0.02), "P": (5.0, 25.0), "D": (1.0, 6.0),
    "alpha": (5.0, 50.0),
}
N_POINTS = 1000


def random_parameters(n: int, seed: int) -> list[PhysicalParameters]:
    rng = np.random.default_rng(seed)
    cols = {k: rng.uniform(lo, hi, n) for k, (lo, hi) in PARAM_RANGES.items()}
    return [PhysicalParameters(**{k: float(v[i]) for k, v in cols.items()}) for i in range(n)]


def pvec(p: PhysicalParameters) -> tuple[float, ...]:
    return (p.kt, p.mg, p.l, p.JA, p.kf, p.F, p.P, p.D, p.alpha)


class References:
    """Lambdified SymPy expressions straight from the stage modules (not from the generator's
    re/im split), as numpy functions of the physical parameters and the extra arguments."""

    def __init__(self) -> None:
        import sympy as sp

        from derive import frequency as Fq
        from derive import linear as L
        from derive import model as M
        from derive import multiple_scales as MS
        from derive import nonlinear as N
        from derive import reduction as R
        from derive import symbols as S

        par = L.derived_parameters()
        phys = S.PHYSICAL

        def f(expr, *args, modules="numpy"):
            return sp.lambdify((*phys, *args), sp.sympify(expr).subs(par), modules=modules)

        nl = {S.rho_g: N.geometric_coefficient()}
        nl.update({S.p_ijk[i]: e for i, e in N.saturation_coefficients().items()})
        d = L.characteristic_function()
        gamma, delta = MS.hopf_coefficients()
        c15, s16 = Fq.harmonic_terms()
        self.derived = {str(k): f(v) for k, v in par.items()}
        self.characteristic = f(d, S.lam, S.tau)
        self.d_lambda = f(sp.diff(d, S.lam), S.lam, S.tau)
        self.d_tau = f(sp.diff(d, S.tau), S.lam, S.tau)
        self.static_boundary = f(L.static_boundary())
        p13, d14 = L.d_subdivision_curves()
        self.d_subdivision = (f(p13, S.omega, S.tau), f(d14, S.omega, S.tau))
        self.alphas = [f(a) for a in Fq.octic_coefficients()]
        self.harmonic = (f(c15, S.omega), f(s16, S.omega))
        self.root_sensitivity = f(Fq.root_sensitivity(), S.lam, S.tau)
        self.cubic = {str(k): f(v.subs(par), S.tau_c) for k, v in nl.items()}
        self.gamma = f(gamma.subs(nl), S.omega_c, S.tau_c)
        self.delta = f(delta.subs(nl), S.omega_c, S.tau_c)
        self.amplitude = sp.lambdify((MS.re_gamma, MS.re_delta, S.tau, S.tau_c),
                                     MS.steady_amplitude(), "numpy")
        q = M.control_torque().subs(M.gain_normalisation())
        self.torque = f(q, M.phi_tau1, M.phi_dot_tau2, M.M_tau3)
        acc = R.angular_acceleration_in_phi().subs(M.gain_normalisation())
        self.rhs = f(acc, M.phi, R.phi_tau3, M.phi_tau1, M.phi_dot_tau2)
        self.scaled_rhs = f(R.scaled_acceleration(), R.x_0, R.x_1, R.x_2, R.v_2, S.tau)
        # high-precision references for the root-solved quantities
        self.mp_alphas = [f(a, modules="mpmath") for a in Fq.octic_coefficients()]
        self.mp_harmonic = (f(c15, S.omega, modules="mpmath"),
                            f(s16, S.omega, modules="mpmath"))
        self.mp_sensitivity = f(Fq.root_sensitivity(), S.lam, S.tau, modules="mpmath")


# --- per-model code (tests/codegen/test_model_codegen.py) -----------------------------------
#: relative tolerance of the model closed forms (C and CasADi vs lambdified SymPy)
MODEL_RTOL = 1e-12


def model_points(desc, n: int, seed: int) -> list[tuple[PhysicalParameters, float]]:
    """n random (parameters, acceleration gain A) for a model; A = 0 without an acceleration
    channel, else uniform in [-0.4, 0.4]."""
    rng = np.random.default_rng(seed)
    accel = rng.uniform(-0.4, 0.4, n) if desc.neutral else np.zeros(n)
    return list(zip(random_parameters(n, seed), (float(a) for a in accel), strict=True))


def rel_error(got, want) -> float:
    """Normwise relative difference max |got - want| / max |want| (scalars, complex, arrays)."""
    g = np.ravel(np.asarray(got, dtype=complex))
    w = np.ravel(np.asarray(want, dtype=complex))
    return float(np.max(np.abs(g - w)) / max(float(np.max(np.abs(w))), 1e-300))


class ModelReferences:
    """Lambdified SymPy of a model's quantities (derive.model_analysis.model_quantities), with
    the few derived forms the generated functions also output (derivatives of D, D on the
    imaginary axis, the coefficients of E1 in x, D at tau = 0)."""

    def __init__(self, desc) -> None:
        import sympy as sp

        from derive import generalised as G
        from derive import symbols as S
        from derive.model_analysis import ARGS, evaluators, model_quantities

        self.desc = desc
        self.evaluators = evaluators(desc)
        q = model_quantities(desc)
        d = q["characteristic"].expr

        def f(expr, *args):
            return sp.lambdify((*ARGS, *args), expr, modules="numpy", cse=True)

        self.d_lambda = f(sp.diff(d, S.lam), S.lam, S.tau)
        self.d_tau = f(sp.diff(d, S.tau), S.lam, S.tau)
        on_axis = d.subs(S.lam, sp.I * S.omega)
        self.on_axis = f((on_axis, sp.diff(on_axis, S.omega), sp.diff(on_axis, S.tau)),
                         S.omega, S.tau)
        self.e1_coefficients = [f(c, S.omega, G.a_plus_b, S.F_r)
                                for c in sp.Poly(q["E1"].expr, G.x_cos).all_coeffs()]
        poly = sp.Poly(sp.expand(d.subs(S.tau, 0)), S.lam)
        self.zero_delay = f(tuple(poly.coeff_monomial(m) for m in (S.lam**2, S.lam, 1)))

    def at(self, p: PhysicalParameters, A: float):
        """ev(name, *args): the lambdified quantity ``name`` at (p, A)."""
        values = [np.float64(v) for v in (*pvec(p), A)]

        def ev(name: str, *args):
            with np.errstate(all="ignore"):
                return self.evaluators[name](*values, *args)

        return ev


_MODEL_REFS: dict = {}


def model_references(desc) -> ModelReferences:
    if desc not in _MODEL_REFS:
        _MODEL_REFS[desc] = ModelReferences(desc)
    return _MODEL_REFS[desc]
