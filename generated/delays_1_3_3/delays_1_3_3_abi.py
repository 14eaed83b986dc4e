# generated from derive/codegen/templates/model/MODEL_abi.py.jinja — do not edit
"""The ABI of delays_1_3_3.h as plain data, for the ctypes loader (derive.backends.c)."""

PREFIX = "delays_1_3_3"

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
        "the physical parameters have no meaning (delays_1_3_3_check_parameters)",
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
        "a work cap (crossings, bracket or polish steps) reached first",
    ),
    8: (
        "PRECISION_LOST",
        "float: crossing frequencies not resolved; use the double library",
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

#: the states of delays_1_3_3_scaled_rhs, in argument order (then tau)
STATES = (
    "x_0",
    "x_1",
    "x_3",
    "v_3",
)

#: the arguments of delays_1_3_3_rhs (phi(t) and the delayed signals, original time)
RHS_INPUTS = (
    "phi_0",
    "phi_1",
    "phi_3",
    "dphi_3",
)

#: the arguments of delays_1_3_3_control_torque (the delayed signals of the channels)
CONTROL_INPUTS = (
    "M_f_1",
    "phi_3",
    "dphi_3",
)

#: struct name -> ((field, C type), ...): the runtime's, then this model's
STRUCTS = {
    "hb_crossing": (
        ("tau", "double"),
        ("omega", "double"),
        ("re_dlambda_dtau", "double"),
        ("direction", "int"),
        ("branch", "int"),
    ),
    "hb_on_axis": (
        ("value_re", "double"),
        ("value_im", "double"),
        ("d_omega_re", "double"),
        ("d_omega_im", "double"),
        ("d_tau_re", "double"),
        ("d_tau_im", "double"),
    ),
    "delays_1_3_3_derived": (
        ("a", "double"),
        ("b", "double"),
        ("r_0", "double"),
        ("F_r", "double"),
    ),
    "delays_1_3_3_characteristic": (
        ("value_re", "double"),
        ("value_im", "double"),
        ("d_lambda_re", "double"),
        ("d_lambda_im", "double"),
        ("d_tau_re", "double"),
        ("d_tau_im", "double"),
    ),
    "delays_1_3_3_quadratic": (
        ("c_2", "double"),
        ("c_1", "double"),
        ("c_0", "double"),
    ),
    "delays_1_3_3_pd_point": (
        ("P_boundary", "double"),
        ("D_boundary", "double"),
    ),
    "delays_1_3_3_hopf": (
        ("re_gamma", "double"),
        ("im_gamma", "double"),
        ("re_delta", "double"),
        ("im_delta", "double"),
    ),
    "delays_1_3_3_delta_parts": (
        ("re_delta_g", "double"),
        ("im_delta_g", "double"),
        ("re_delta_s", "double"),
        ("im_delta_s", "double"),
    ),
    "delays_1_3_3_rhs_derivatives": (
        ("phi_ddot", "double"),
        ("d_phi_0", "double"),
        ("d_phi_1", "double"),
        ("d_phi_3", "double"),
        ("d_dphi_3", "double"),
    ),
    "delays_1_3_3_scaled_rhs_derivatives": (
        ("x_ddot", "double"),
        ("d_x_0", "double"),
        ("d_x_1", "double"),
        ("d_x_3", "double"),
        ("d_v_3", "double"),
        ("d_tau", "double"),
    ),
    "delays_1_3_3_hopf_result": (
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

#: closed-form function -> (takes parameters, scalar arguments, output struct or None,
#: output array or None, outputs)
FUNCTIONS = {
    "delays_1_3_3_derived_parameters": (
        True,
        (
        ),
        "delays_1_3_3_derived",
        None,
        (
            "a",
            "b",
            "r_0",
            "F_r",
        ),
    ),
    "delays_1_3_3_frequency_coefficients": (
        True,
        (
        ),
        None,
        "coefficients",
        (
            "c_0",
            "c_1",
            "c_2",
            "c_3",
            "c_4",
            "c_5",
            "c_6",
            "c_7",
            "c_8",
            "c_9",
            "c_10",
            "c_11",
            "c_12",
        ),
    ),
    "delays_1_3_3_elimination_coefficients": (
        True,
        (
            "omega",
        ),
        None,
        "coefficients",
        (
            "e_0",
            "e_1",
            "e_2",
            "e_3",
            "e_4",
            "e_5",
        ),
    ),
    "delays_1_3_3_delay_coefficients": (
        True,
        (
            "omega",
        ),
        None,
        "coefficients",
        (
            "a_0_re",
            "a_0_im",
            "a_1_re",
            "a_1_im",
            "a_2_re",
            "a_2_im",
            "a_3_re",
            "a_3_im",
        ),
    ),
    "delays_1_3_3_axis_polynomials": (
        True,
        (
            "omega",
            "x",
        ),
        None,
        "parts",
        (
            "R0",
            "R1",
            "I0",
            "I1",
        ),
    ),
    "delays_1_3_3_characteristic_function": (
        True,
        (
            "tau",
            "lambda_re",
            "lambda_im",
        ),
        "delays_1_3_3_characteristic",
        None,
        (
            "value_re",
            "value_im",
            "d_lambda_re",
            "d_lambda_im",
            "d_tau_re",
            "d_tau_im",
        ),
    ),
    "delays_1_3_3_characteristic_on_axis": (
        True,
        (
            "omega",
            "tau",
        ),
        "hb_on_axis",
        None,
        (
            "value_re",
            "value_im",
            "d_omega_re",
            "d_omega_im",
            "d_tau_re",
            "d_tau_im",
        ),
    ),
    "delays_1_3_3_root_sensitivity": (
        True,
        (
            "tau",
            "lambda_re",
            "lambda_im",
        ),
        None,
        None,
        (
            "re_dlambda_dtau",
            "im_dlambda_dtau",
        ),
    ),
    "delays_1_3_3_zero_delay_polynomial": (
        True,
        (
        ),
        "delays_1_3_3_quadratic",
        None,
        (
            "c_2",
            "c_1",
            "c_0",
        ),
    ),
    "delays_1_3_3_static_boundary": (
        True,
        (
        ),
        None,
        None,
        (
            "P_static",
        ),
    ),
    "delays_1_3_3_d_subdivision": (
        True,
        (
            "omega",
            "tau",
        ),
        "delays_1_3_3_pd_point",
        None,
        (
            "P_boundary",
            "D_boundary",
        ),
    ),
    "delays_1_3_3_hopf_coefficients": (
        True,
        (
            "omega_c",
            "tau_c",
        ),
        "delays_1_3_3_hopf",
        None,
        (
            "re_gamma",
            "im_gamma",
            "re_delta",
            "im_delta",
        ),
    ),
    "delays_1_3_3_hopf_coefficients_direct": (
        True,
        (
            "omega_c",
            "tau_c",
        ),
        "delays_1_3_3_hopf",
        None,
        (
            "re_gamma",
            "im_gamma",
            "re_delta",
            "im_delta",
        ),
    ),
    "delays_1_3_3_steady_amplitude": (
        False,
        (
            "Re_gamma",
            "Re_Delta",
            "tau",
            "tau_c",
        ),
        None,
        None,
        (
            "rho",
        ),
    ),
    "delays_1_3_3_delta_split": (
        True,
        (
            "omega_c",
            "tau_c",
        ),
        "delays_1_3_3_delta_parts",
        None,
        (
            "re_delta_g",
            "im_delta_g",
            "re_delta_s",
            "im_delta_s",
        ),
    ),
    "delays_1_3_3_alpha_bautin": (
        False,
        (
            "Re_Delta_geometric",
            "Re_Delta_saturation",
        ),
        None,
        None,
        (
            "alpha_B",
        ),
    ),
    "delays_1_3_3_control_torque": (
        True,
        (
            "M_f_1",
            "phi_3",
            "dphi_3",
        ),
        None,
        None,
        (
            "Q",
        ),
    ),
    "delays_1_3_3_foot_moment": (
        True,
        (
            "varphi",
        ),
        None,
        None,
        (
            "M_f",
        ),
    ),
    "delays_1_3_3_plant_acceleration": (
        True,
        (
            "varphi",
            "Q",
        ),
        None,
        None,
        (
            "phi_ddot",
        ),
    ),
    "delays_1_3_3_rhs": (
        True,
        (
            "phi_0",
            "phi_1",
            "phi_3",
            "dphi_3",
        ),
        None,
        None,
        (
            "phi_ddot",
        ),
    ),
    "delays_1_3_3_rhs_jacobian": (
        True,
        (
            "phi_0",
            "phi_1",
            "phi_3",
            "dphi_3",
        ),
        "delays_1_3_3_rhs_derivatives",
        None,
        (
            "phi_ddot",
            "d_phi_0",
            "d_phi_1",
            "d_phi_3",
            "d_dphi_3",
        ),
    ),
    "delays_1_3_3_scaled_rhs": (
        True,
        (
            "x_0",
            "x_1",
            "x_3",
            "v_3",
            "tau",
        ),
        None,
        None,
        (
            "x_ddot",
        ),
    ),
    "delays_1_3_3_scaled_rhs_jacobian": (
        True,
        (
            "x_0",
            "x_1",
            "x_3",
            "v_3",
            "tau",
        ),
        "delays_1_3_3_scaled_rhs_derivatives",
        None,
        (
            "x_ddot",
            "d_x_0",
            "d_x_1",
            "d_x_3",
            "d_v_3",
            "d_tau",
        ),
    ),
}

FREQUENCY_DEGREE = 12
ELIMINATION_DEGREE = 5
MAX_FREQUENCIES = 6
