# generated from templates/c/balance_abi.py.jinja — do not edit
"""The ABI of generated/c/balance.h as plain data, for the ctypes loader (derive.codegen.loader)."""

#: status value -> (name, meaning)
STATUSES = {
    0: (
        "OK",
        "success; every output is finite",
    ),
    1: (
        "INVALID_ARGUMENT",
        "a NULL pointer, or a scalar argument outside its domain",
    ),
    2: (
        "INVALID_PARAMETER",
        "the physical parameters have no meaning (balance_check_parameters)",
    ),
    3: (
        "NONFINITE",
        "the result overflowed or is undefined (division by zero) at this point",
    ),
    4: (
        "NO_SOLUTION",
        "the requested quantity does not exist here (e.g. (36) below tau_c)",
    ),
    5: (
        "NO_CROSSING",
        "no loss of stability for 0 < tau <= tau_max",
    ),
    6: (
        "BUFFER_TOO_SMALL",
        "more crossings than the buffer holds (count says how many)",
    ),
    7: (
        "LIMIT_REACHED",
        "more than BALANCE_MAX_CROSSINGS crossings below tau_max",
    ),
}

PARAMETER_FIELDS = (
    "k_t",
    "mg",
    "l",
    "J_A",
    "k_f",
    "F",
    "P",
    "D",
    "alpha",
)

#: struct name -> ((field, C type), ...)
STRUCTS = {
    "balance_derived": (
        ("a", "double"),
        ("b", "double"),
        ("r_0", "double"),
        ("F_r", "double"),
    ),
    "balance_characteristic": (
        ("value_re", "double"),
        ("value_im", "double"),
        ("d_lambda_re", "double"),
        ("d_lambda_im", "double"),
        ("d_tau_re", "double"),
        ("d_tau_im", "double"),
    ),
    "balance_on_axis": (
        ("value_re", "double"),
        ("value_im", "double"),
        ("d_omega_re", "double"),
        ("d_omega_im", "double"),
        ("d_tau_re", "double"),
        ("d_tau_im", "double"),
    ),
    "balance_quadratic": (
        ("c_1", "double"),
        ("c_0", "double"),
    ),
    "balance_octic": (
        ("alpha_1", "double"),
        ("alpha_2", "double"),
        ("alpha_3", "double"),
        ("alpha_4", "double"),
    ),
    "balance_cubic": (
        ("rho_g", "double"),
        ("p_300", "double"),
        ("p_210", "double"),
        ("p_201", "double"),
        ("p_120", "double"),
        ("p_111", "double"),
        ("p_102", "double"),
        ("p_030", "double"),
        ("p_021", "double"),
        ("p_012", "double"),
        ("p_003", "double"),
    ),
    "balance_hopf": (
        ("re_gamma", "double"),
        ("im_gamma", "double"),
        ("re_delta", "double"),
        ("im_delta", "double"),
    ),
    "balance_rhs_derivatives": (
        ("phi_ddot", "double"),
        ("d_phi", "double"),
        ("d_phi_tau3", "double"),
        ("d_phi_tau1", "double"),
        ("d_dphi_tau2", "double"),
    ),
    "balance_scaled_rhs_derivatives": (
        ("x_ddot", "double"),
        ("d_x_0", "double"),
        ("d_x_1", "double"),
        ("d_x_2", "double"),
        ("d_v_2", "double"),
        ("d_tau", "double"),
    ),
    "balance_crossing": (
        ("tau", "double"),
        ("omega", "double"),
        ("re_dlambda_dtau", "double"),
        ("direction", "int"),
        ("branch", "int"),
    ),
    "balance_hopf_result": (
        ("tau_c", "double"),
        ("omega_c", "double"),
        ("re_gamma", "double"),
        ("im_gamma", "double"),
        ("re_delta", "double"),
        ("im_delta", "double"),
        ("supercritical", "int"),
        ("branch", "int"),
        ("unstable_roots_at_zero_delay", "int"),
    ),
}

#: closed-form function -> (takes parameters, scalar arguments, output struct or None, outputs)
FUNCTIONS = {
    "balance_derived_parameters": (
        True,
        (
        ),
        "balance_derived",
        (
            "a",
            "b",
            "r_0",
            "F_r",
        ),
    ),
    "balance_characteristic_function": (
        True,
        (
            "tau",
            "lambda_re",
            "lambda_im",
        ),
        "balance_characteristic",
        (
            "value_re",
            "value_im",
            "d_lambda_re",
            "d_lambda_im",
            "d_tau_re",
            "d_tau_im",
        ),
    ),
    "balance_characteristic_on_axis": (
        True,
        (
            "omega",
            "tau",
        ),
        "balance_on_axis",
        (
            "value_re",
            "value_im",
            "d_omega_re",
            "d_omega_im",
            "d_tau_re",
            "d_tau_im",
        ),
    ),
    "balance_zero_delay_polynomial": (
        True,
        (
        ),
        "balance_quadratic",
        (
            "c_1",
            "c_0",
        ),
    ),
    "balance_static_boundary": (
        True,
        (
        ),
        None,
        (
            "P_boundary",
        ),
    ),
    "balance_d_subdivision": (
        True,
        (
            "omega",
            "tau",
        ),
        None,
        (
            "P_boundary",
            "D_boundary",
        ),
    ),
    "balance_octic_coefficients": (
        True,
        (
        ),
        "balance_octic",
        (
            "alpha_1",
            "alpha_2",
            "alpha_3",
            "alpha_4",
        ),
    ),
    "balance_harmonic_terms": (
        True,
        (
            "omega",
        ),
        None,
        (
            "cos_omega_tau",
            "sin_omega_tau",
        ),
    ),
    "balance_crossing_direction": (
        True,
        (
            "omega",
            "tau",
        ),
        None,
        (
            "re_dlambda_dtau",
            "im_dlambda_dtau",
        ),
    ),
    "balance_cubic_coefficients": (
        True,
        (
            "tau_c",
        ),
        "balance_cubic",
        (
            "rho_g",
            "p_300",
            "p_210",
            "p_201",
            "p_120",
            "p_111",
            "p_102",
            "p_030",
            "p_021",
            "p_012",
            "p_003",
        ),
    ),
    "balance_hopf_coefficients": (
        True,
        (
            "omega_c",
            "tau_c",
        ),
        "balance_hopf",
        (
            "re_gamma",
            "im_gamma",
            "re_delta",
            "im_delta",
        ),
    ),
    "balance_steady_amplitude": (
        False,
        (
            "re_gamma",
            "re_delta",
            "tau",
            "tau_c",
        ),
        None,
        (
            "rho",
        ),
    ),
    "balance_control_torque": (
        True,
        (
            "phi_tau1",
            "dphi_tau2",
            "M_tau3",
        ),
        None,
        (
            "Q",
        ),
    ),
    "balance_foot_moment": (
        True,
        (
            "phi",
        ),
        None,
        (
            "M_f",
        ),
    ),
    "balance_plant_acceleration": (
        True,
        (
            "phi",
            "Q",
        ),
        None,
        (
            "phi_ddot",
        ),
    ),
    "balance_rhs": (
        True,
        (
            "phi",
            "phi_tau3",
            "phi_tau1",
            "dphi_tau2",
        ),
        None,
        (
            "phi_ddot",
        ),
    ),
    "balance_rhs_jacobian": (
        True,
        (
            "phi",
            "phi_tau3",
            "phi_tau1",
            "dphi_tau2",
        ),
        "balance_rhs_derivatives",
        (
            "phi_ddot",
            "d_phi",
            "d_phi_tau3",
            "d_phi_tau1",
            "d_dphi_tau2",
        ),
    ),
    "balance_scaled_rhs": (
        True,
        (
            "x_0",
            "x_1",
            "x_2",
            "v_2",
            "tau",
        ),
        None,
        (
            "x_ddot",
        ),
    ),
    "balance_scaled_rhs_jacobian": (
        True,
        (
            "x_0",
            "x_1",
            "x_2",
            "v_2",
            "tau",
        ),
        "balance_scaled_rhs_derivatives",
        (
            "x_ddot",
            "d_x_0",
            "d_x_1",
            "d_x_2",
            "d_v_2",
            "d_tau",
        ),
    ),
}

MAX_CROSSINGS = 100000
