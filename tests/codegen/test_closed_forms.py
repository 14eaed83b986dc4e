"""Every closed form of every shipped model, generated C and generated CasADi, against the
model's derived SymPy quantities (derive.cache.model_quantities) lambdified here, at random
parameter points and arguments.

The references are built from the quantities themselves, not from the generator's re/im
split, CSE or stages: gamma = -secular_mu/secular_rdot, Delta = -secular_cubic/secular_rdot,
gamma_direct = i omega_c + tau_c d lambda/d tau, Delta_direct = resonant_cubic /
projection_denominator, the derivative of D(i omega) in omega as i dD/dlambda, the Jacobians
as sympy.diff of rhs and scaled_rhs.

The error of one function is the largest over points and outputs of
|got - want| / max(|want|, 1e-3 max_points |want|): relative, floored at a thousandth of the
output's scale (a Jacobian entry of a saturated tanh underflows to 0 in the reference).
"""

from __future__ import annotations

import casadi as ca
import numpy as np
import pytest
from codegen_helpers import (
    CLOSED_FORMS,
    MODELS,
    casadi_function,
    library,
    pvec,
    random_points,
    references,
)

N_POINTS = 300
#: largest error per function, C and CasADi (run ``pytest -s`` to print the measured maxima).
#: Each tolerance is 2-17x the maximum measured over every model and both backends (300
#: points, seeds below; measured after the last change of the generated code), noted after it.
TOLERANCE = {
    "derived_parameters": 4e-15,  # 3.8e-16
    "frequency_coefficients": 1e-12,  # 1.0e-13
    "elimination_coefficients": 3e-13,  # 3.1e-14
    "delay_coefficients": 1e-14,  # 1.0e-15
    "axis_polynomials": 1e-13,  # 3.3e-14
    "characteristic_function": 7e-13,  # 1.3e-13
    "characteristic_on_axis": 6e-13,  # 1.5e-13
    "root_sensitivity": 9e-13,  # 1.4e-13
    "zero_delay_polynomial": 1e-15,  # 0 (the same few operations)
    "static_boundary": 3e-13,  # 3.1e-14
    "d_subdivision": 2e-13,  # 8.7e-14
    "hopf_coefficients": 2e-12,  # 2.4e-13
    "hopf_coefficients_direct": 2e-12,  # 1.3e-13
    "steady_amplitude": 1e-15,  # 0
    "delta_split": 2e-12,  # as hopf_coefficients
    "alpha_bautin": 1e-15,  # the same operations
    "control_torque": 4e-15,  # 2.4e-16
    "foot_moment": 1e-15,  # 0
    "plant_acceleration": 1e-15,  # 0
    "rhs": 1e-13,  # 4.2e-15
    "rhs_jacobian": 4e-12,  # 3.7e-13
    "scaled_rhs": 1.5e-13,  # 3.9e-14
    "scaled_rhs_jacobian": 5e-12,  # 4.3e-13
}
#: plausible ranges of the scalar arguments, by name (then by kind: x_n, phi_n, v_n, ...)
ARGUMENT_RANGES = {
    "omega": (0.5, 8.0), "tau": (0.03, 0.4), "lambda_re": (-2.0, 2.0),
    "lambda_im": (-10.0, 10.0), "x": (-1.0, 1.0), "omega_c": (2.0, 4.5), "tau_c": (0.05, 0.25),
    "Re_gamma": (0.5, 5.0), "Re_Delta": (-500.0, -10.0), "varphi": (-0.3, 0.3),
    "Re_Delta_geometric": (1e-3, 0.1), "Re_Delta_saturation": (-1e5, -1e2),
    "Q": (-15.0, 15.0),
}
KIND_RANGES = {"x": (-0.3, 0.3), "phi": (-0.3, 0.3), "v": (-0.5, 0.5), "w": (-0.5, 0.5),
               "dphi": (-2.0, 2.0), "ddphi": (-5.0, 5.0), "M_f": (-80.0, 80.0)}

#: measured maxima: (model, function, backend) -> error (printed by the last test)
MEASURED: dict[tuple[str, str, str], float] = {}


def arguments(function: str, names: tuple[str, ...], rng: np.random.Generator, n: int
              ) -> list[np.ndarray]:
    out = []
    for a in names:
        lo, hi = ARGUMENT_RANGES.get(a) or KIND_RANGES[a.rpartition("_")[0]]
        out.append(rng.uniform(lo, hi, n))
    if function == "steady_amplitude":  # tau above tau_c, Re gamma > 0 > Re Delta: (36) real
        out[2] = out[3] * (1.0 + rng.uniform(1e-3, 0.5, n))
    return out


def error(got: np.ndarray, want: np.ndarray) -> float:
    scale = np.maximum(1e-3 * np.max(np.abs(want), axis=0), 1e-300)  # 1e-300: an output
    return float(np.max(np.abs(got - want) / np.maximum(np.abs(want), scale)))  # that is 0


class Case:
    """One model's random points, arguments and reference values of every function."""

    def __init__(self, name: str) -> None:
        self.name = name
        self.lib = library(name)
        ref = references(name)
        self.points = random_points(ref.desc, N_POINTS, seed=5)
        self.P = np.array([pvec(p) + [A] for p, A in self.points])
        rng = np.random.default_rng(11)
        self.functions = {}
        for full, (uses_p, names, _, _, outputs) in self.lib.abi.FUNCTIONS.items():
            fn = full.removeprefix(f"{self.lib.prefix}_")
            args = arguments(fn, names, rng, N_POINTS)
            want = ref.outputs(fn, self.P, args)
            assert want.shape == (N_POINTS, len(outputs)), fn
            assert np.all(np.isfinite(want)), f"{fn}: non-finite reference values"
            self.functions[fn] = (uses_p, names, args, want)


_CASES: dict[str, Case] = {}


def case(name: str) -> Case:
    if name not in _CASES:
        _CASES[name] = Case(name)
    return _CASES[name]


def check(name: str, backend: str, values) -> None:  # noqa: ANN001 - fn -> (n, outputs)
    c = case(name)
    failed = []
    for fn, (_, _, _, want) in c.functions.items():
        err = error(values(c, fn), want)
        MEASURED[(name, fn, backend)] = err
        if not err <= TOLERANCE[fn]:
            failed.append(f"{fn}: {err:.2e} > {TOLERANCE[fn]:.0e}")
    assert not failed, f"{name} ({backend}) differs from the lambdified SymPy: " + "; ".join(failed)


def test_every_generated_function_has_a_reference_and_a_tolerance():
    assert tuple(TOLERANCE) == CLOSED_FORMS
    for name in MODELS:
        fns = {f.removeprefix(f"{name}_") for f in library(name).abi.FUNCTIONS}
        assert fns == set(TOLERANCE), (name, sorted(fns ^ set(TOLERANCE)))


@pytest.mark.parametrize("name", MODELS)
def test_c_closed_forms_against_sympy(name):
    def values(c: Case, fn: str) -> np.ndarray:
        uses_p, _, args, _ = c.functions[fn]
        rows = []
        for i, (p, A) in enumerate(c.points):
            r = c.lib.call(fn, p if uses_p else None, *(a[i] for a in args), A=A)
            assert r.ok, f"{fn} at point {i}: status {r.name}"
            rows.append(list(r.values.values()))
        return np.array(rows)

    check(name, "c", values)


@pytest.mark.parametrize("name", MODELS)
def test_casadi_closed_forms_against_sympy(name):
    def values(c: Case, fn: str) -> np.ndarray:
        uses_p, names, args, _ = c.functions[fn]
        f = casadi_function(name, fn)
        assert list(f.name_in()) == (["p", "A"] if uses_p else []) + list(names), fn
        ins = ([ca.DM(c.P[:, :9].T), ca.DM(c.P[:, 9:].T)] if uses_p else []) \
            + [ca.DM(a[None, :]) for a in args]
        out = f.map(N_POINTS)(*ins)
        out = [out] if isinstance(out, ca.DM) else out
        return np.column_stack([np.asarray(o).ravel() for o in out])

    check(name, "casadi", values)


def test_report_measured_maxima():
    """Not a check: the measured maxima behind TOLERANCE (run with -s)."""
    for fn in TOLERANCE:
        errs = {k: v for k, v in MEASURED.items() if k[1] == fn}
        if errs:
            (model, _, backend), worst = max(errs.items(), key=lambda kv: kv[1])
            print(f"closed form {fn:28s} max {worst:.1e} ({model}, {backend}), "
                  f"tolerance {TOLERANCE[fn]:.0e}")
