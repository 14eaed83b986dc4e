"""SymPy symbols of the paper, named in the paper's own words.

Every stage of the derivation takes its symbols from here, so that expressions built by
different modules (and the hand-typed printed formulas in :mod:`derive.paper`) can be compared
directly.  Physical parameters are declared positive, which is what they are for the model
(Table 1 and point M); the symbolic results hold for the physical region.
"""

from __future__ import annotations

import sympy as sp

# --- time and delays ------------------------------------------------------------------------
t = sp.Symbol("t", real=True)  # original time (s)
T = sp.Symbol("T", real=True)  # scaled time T = t / tau, (22)
tau = sp.Symbol("tau", positive=True)  # foot-pressure delay tau_3 = tau; tau_1 = tau_2 = 2 tau
tau_c = sp.Symbol("tau_c", positive=True)  # critical delay, (18)
mu = sp.Symbol("mu", real=True)  # bifurcation parameter tau = tau_c + mu, (20)

# --- body (Table 1) -------------------------------------------------------------------------
k_t = sp.Symbol("k_t", positive=True)  # ankle stiffness (Nm)
mg = sp.Symbol("mg", positive=True)  # body weight m g (N)
l = sp.Symbol("l", positive=True)  # heel to centre of mass (m)
J_A = sp.Symbol("J_A", positive=True)  # inertia about the ankle (kg m^2)
J_1 = sp.Symbol("J_1", nonnegative=True)  # foot inertia about the ankle (set to 0)
k_f = sp.Symbol("k_f", positive=True)  # foot torsional stiffness (Nm)
alpha = sp.Symbol("alpha", positive=True)  # active torque limit (Nm), (5)

# --- control gains, (5) and their normalised forms after (7) --------------------------------
K_p = sp.Symbol("K_p", positive=True)
K_d = sp.Symbol("K_d", positive=True)
K_f = sp.Symbol("K_f", positive=True)
P = sp.Symbol("P", positive=True)  # K_p / J_A (s^-2)
D = sp.Symbol("D", positive=True)  # K_d / J_A (s^-1)
F = sp.Symbol("F", positive=True)  # K_f / J_A (kg^-1 m^-2)

# --- derived parameters ---------------------------------------------------------------------
a = sp.Symbol("a", real=True)  # (mgl - k_t)/J_A, after (7)
b = sp.Symbol("b", positive=True)  # k_t^2 / (J_A (k_f + k_t)), after (7)
r_0 = sp.Symbol("r_0", positive=True)  # k_t / (k_f + k_t), after (3)
F_r = sp.Symbol("F_r", positive=True)  # F k_f r_0, after (23)

# --- linear analysis ------------------------------------------------------------------------
lam = sp.Symbol("lambda")  # characteristic exponent, (8)
omega = sp.Symbol("omega", positive=True)  # frequency on the imaginary axis, (10)-(17)
omega_c = sp.Symbol("omega_c", positive=True)  # critical frequency
s = sp.Symbol("s", positive=True)  # s = omega^2, the argument of the quartic (17)
k = sp.Symbol("k", integer=True, nonnegative=True)  # branch index of (18)

# --- nonlinear analysis ---------------------------------------------------------------------
epsilon = sp.Symbol("epsilon", positive=True)  # small parameter, (24)
mu_1 = sp.Symbol("mu_1", real=True)  # detuning mu = epsilon mu_1, (24)
rho_g = sp.Symbol("rho_g", real=True)  # geometric cubic coefficient, (23)
#: p_ijk of (23): coefficient of x^i(T-2) x'^j(T-2) x^k(T-1)
P_IJK_INDICES: tuple[tuple[int, int, int], ...] = tuple(
    sorted(
        ((i, j, kk) for i in range(4) for j in range(4) for kk in range(4) if i + j + kk == 3),
        reverse=True,
    )
)
p_ijk: dict[tuple[int, int, int], sp.Symbol] = {
    idx: sp.Symbol(f"p_{idx[0]}{idx[1]}{idx[2]}", real=True) for idx in P_IJK_INDICES
}

#: the physical parameter symbols in the order the command line and the C struct use
PHYSICAL = (k_t, mg, l, J_A, k_f, F, P, D, alpha)
