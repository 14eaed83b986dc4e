"""CasADi target: generated/casadi/balance_casadi.py, a module of casadi.Function builders (SX).

The closed forms are the same specifications as the C library (:mod:`.functions`), printed by
:mod:`.casadi_printer` after the same CSE.  Where the issue asks for derivatives, CasADi's own
algorithmic differentiation supplies them (the lambda- and tau-derivatives of (8), the
Jacobians of the right-hand sides), so comparing with the C -- whose derivatives SymPy
wrote -- is an independent check.
"""

from __future__ import annotations

from dataclasses import replace
from functools import cache

from derive.codegen import functions as FN
from derive.codegen.casadi_printer import casadi_code
from derive.codegen.codegen_util import PARAMETER_FIELDS, FunctionSpec, c_function_data
from derive.codegen.render import render

TARGET = "casadi/balance_casadi.py"
TEMPLATE = "casadi/balance_casadi.py.jinja"


def _entry(spec: FunctionSpec, name: str, ad: tuple[tuple[str, str, str], ...] = (),
           jacobian: tuple[str, ...] = ()) -> dict:
    data = c_function_data(spec, printer=casadi_code)
    inputs = (["p"] if spec.uses_parameters else []) + [a["name"] for a in data["arguments"]]
    outputs = [o["name"] for o in data["outputs"]]
    return {
        **data,
        "py_name": name,
        "inputs": inputs,
        "output_names": outputs + [n for n, _, _ in ad],
        "output_locals": [o["local"] for o in data["outputs"]] + [f"r_{n}" for n, _, _ in ad],
        "ad": [{"name": f"r_{n}", "of": f"r_{of}", "wrt": wrt} for n, of, wrt in ad],
        "jacobian": list(jacobian),
    }


@cache
def casadi_context() -> dict:
    ch = FN.characteristic_spec()
    ch_value = replace(ch, outputs=ch.outputs[:2], output_struct=None,
                       brief="Characteristic function (8) at complex lambda; lambda- and "
                             "tau-derivatives by CasADi AD.")
    rhs, srhs = FN.rhs_spec(), FN.scaled_rhs_spec()
    entries = [
        _entry(FN.derived_parameters_spec(), "derived_parameters"),
        _entry(ch_value, "characteristic_function",
               ad=(("d_lambda_re", "value_re", "lambda_re"),
                   ("d_lambda_im", "value_im", "lambda_re"),
                   ("d_tau_re", "value_re", "tau"), ("d_tau_im", "value_im", "tau"))),
        _entry(FN.static_boundary_spec(), "static_boundary"),
        _entry(FN.d_subdivision_spec(), "d_subdivision"),
        _entry(FN.octic_spec(), "octic_coefficients"),
        _entry(FN.harmonic_spec(), "harmonic_terms"),
        _entry(FN.crossing_direction_spec(), "crossing_direction"),
        _entry(FN.cubic_spec(), "cubic_coefficients"),
        _entry(FN.hopf_spec(), "hopf_coefficients"),
        _entry(FN.amplitude_spec(), "steady_amplitude"),
        _entry(FN.control_torque_spec(), "control_torque"),
        _entry(rhs, "rhs"),
        _entry(rhs, "rhs_jacobian", jacobian=tuple(a.name for a in rhs.arguments)),
        _entry(srhs, "scaled_rhs"),
        _entry(srhs, "scaled_rhs_jacobian", jacobian=tuple(a.name for a in srhs.arguments)),
    ]
    return {
        "parameter_fields": [{"name": n, "doc": d} for n, _, d in PARAMETER_FIELDS],
        "functions": entries,
    }


def rendered_files() -> dict[str, str]:
    return {TARGET: render(TEMPLATE, **casadi_context())}
