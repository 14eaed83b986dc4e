# generated from derive/codegen/templates/model/MODEL_abi.py.jinja — do not edit
"""The ABI of paper_acceleration.h as plain data, for the ctypes loader (derive.backends.c)."""

PREFIX = "paper_acceleration"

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
        "the physical parameters have no meaning (paper_acceleration_check_parameters)",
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
    "A",
)

#: the states of paper_acceleration_scaled_rhs, in argument order (then tau)
STATES = (
    "x_0",
    "x_1",
    "x_2",
    "v_2",
    "w_2",
)

#: the arguments of paper_acceleration_rhs (phi(t) and the delayed signals, original time)
RHS_INPUTS = (
    "phi_0",
    "phi_1",
    "phi_2",
    "dphi_2",
    "ddphi_2",
)

#: the arguments of paper_acceleration_control_torque (the delayed signals of the channels)
CONTROL_INPUTS = (
    "M_f_1",
    "phi_2",
    "dphi_2",
    "ddphi_2",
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
    "paper_acceleration_derived": (
        ("a", "double"),
        ("b", "double"),
        ("r_0", "double"),
        ("F_r", "double"),
    ),
    "paper_acceleration_characteristic": (
        ("value_re", "double"),
        ("value_im", "double"),
        ("d_lambda_re", "double"),
        ("d_lambda_im", "double"),
        ("d_tau_re", "double"),
        ("d_tau_im", "double"),
    ),
    "paper_acceleration_quadratic": (
        ("c_2", "double"),
        ("c_1", "double"),
        ("c_0", "double"),
    ),
    "paper_acceleration_pd_point": (
        ("P_boundary", "double"),
        ("D_boundary", "double"),
    ),
    "paper_acceleration_hopf": (
        ("re_gamma", "double"),
        ("im_gamma", "double"),
        ("re_delta", "double"),
        ("im_delta", "double"),
    ),
    "paper_acceleration_delta_parts": (
        ("re_delta_g", "double"),
        ("im_delta_g", "double"),
        ("re_delta_s", "double"),
        ("im_delta_s", "double"),
    ),
    "paper_acceleration_rhs_derivatives": (
        ("phi_ddot", "double"),
        ("d_phi_0", "double"),
        ("d_phi_1", "double"),
        ("d_phi_2", "double"),
        ("d_dphi_2", "double"),
        ("d_ddphi_2", "double"),
    ),
    "paper_acceleration_scaled_rhs_derivatives": (
        ("x_ddot", "double"),
        ("d_x_0", "double"),
        ("d_x_1", "double"),
        ("d_x_2", "double"),
        ("d_v_2", "double"),
        ("d_w_2", "double"),
        ("d_tau", "double"),
    ),
    "paper_acceleration_hopf_result": (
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
    "paper_acceleration_derived_parameters": (
        True,
        (
        ),
        "paper_acceleration_derived",
        None,
        (
            "a",
            "b",
            "r_0",
            "F_r",
        ),
    ),
    "paper_acceleration_frequency_coefficients": (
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
        ),
    ),
    "paper_acceleration_elimination_coefficients": (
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
        ),
    ),
    "paper_acceleration_delay_coefficients": (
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
        ),
    ),
    "paper_acceleration_axis_polynomials": (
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
    "paper_acceleration_characteristic_function": (
        True,
        (
            "tau",
            "lambda_re",
            "lambda_im",
        ),
        "paper_acceleration_characteristic",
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
    "paper_acceleration_characteristic_on_axis": (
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
    "paper_acceleration_root_sensitivity": (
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
    "paper_acceleration_zero_delay_polynomial": (
        True,
        (
        ),
        "paper_acceleration_quadratic",
        None,
        (
            "c_2",
            "c_1",
            "c_0",
        ),
    ),
    "paper_acceleration_static_boundary": (
        True,
        (
        ),
        None,
        None,
        (
            "P_static",
        ),
    ),
    "paper_acceleration_d_subdivision": (
        True,
        (
            "omega",
            "tau",
        ),
        "paper_acceleration_pd_point",
        None,
        (
            "P_boundary",
            "D_boundary",
        ),
    ),
    "paper_acceleration_hopf_coefficients": (
        True,
        (
            "omega_c",
            "tau_c",
        ),
        "paper_acceleration_hopf",
        None,
        (
            "re_gamma",
            "im_gamma",
            "re_delta",
            "im_delta",
        ),
    ),
    "paper_acceleration_hopf_coefficients_direct": (
        True,
        (
            "omega_c",
            "tau_c",
        ),
        "paper_acceleration_hopf",
        None,
        (
            "re_gamma",
            "im_gamma",
            "re_delta",
            "im_delta",
        ),
    ),
    "paper_acceleration_steady_amplitude": (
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
    "paper_acceleration_delta_split": (
        True,
        (
            "omega_c",
            "tau_c",
        ),
        "paper_acceleration_delta_parts",
        None,
        (
            "re_delta_g",
            "im_delta_g",
            "re_delta_s",
            "im_delta_s",
        ),
    ),
    "paper_acceleration_alpha_bautin": (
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
    "paper_acceleration_control_torque": (
        True,
        (
            "M_f_1",
            "phi_2",
            "dphi_2",
            "ddphi_2",
        ),
        None,
        None,
        (
            "Q",
        ),
    ),
    "paper_acceleration_foot_moment": (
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
    "paper_acceleration_plant_acceleration": (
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
    "paper_acceleration_rhs": (
        True,
        (
            "phi_0",
            "phi_1",
            "phi_2",
            "dphi_2",
            "ddphi_2",
        ),
        None,
        None,
        (
            "phi_ddot",
        ),
    ),
    "paper_acceleration_rhs_jacobian": (
        True,
        (
            "phi_0",
            "phi_1",
            "phi_2",
            "dphi_2",
            "ddphi_2",
        ),
        "paper_acceleration_rhs_derivatives",
        None,
        (
            "phi_ddot",
            "d_phi_0",
            "d_phi_1",
            "d_phi_2",
            "d_dphi_2",
            "d_ddphi_2",
        ),
    ),
    "paper_acceleration_scaled_rhs": (
        True,
        (
            "x_0",
            "x_1",
            "x_2",
            "v_2",
            "w_2",
            "tau",
        ),
        None,
        None,
        (
            "x_ddot",
        ),
    ),
    "paper_acceleration_scaled_rhs_jacobian": (
        True,
        (
            "x_0",
            "x_1",
            "x_2",
            "v_2",
            "w_2",
            "tau",
        ),
        "paper_acceleration_scaled_rhs_derivatives",
        None,
        (
            "x_ddot",
            "d_x_0",
            "d_x_1",
            "d_x_2",
            "d_v_2",
            "d_w_2",
            "d_tau",
        ),
    ),
}

FREQUENCY_DEGREE = 8
ELIMINATION_DEGREE = 3
MAX_FREQUENCIES = 4
