"""Collocation of periodic orbits: exact Jacobian, Newton, mesh convergence, Floquet multipliers,
and the branch of every model from its Hopf point to the saddles."""

from __future__ import annotations

import numpy as np
import pytest

from derive.numeric.collocation import (
    CollocationOptions,
    CollocationSystem,
    Mesh,
    Orbit,
    floquet_multipliers,
    remesh_vector,
    summarise_multipliers,
)
from derive.numeric.continuation import hopf_start, orbit_at_amplitude, orbit_at_tau
from derive.numeric.linear import SpectralOptions, rightmost_roots


def _orbit_near(branch, tau):
    return min(branch.points[1:], key=lambda p: abs(p.tau - tau)).orbit


def _solve(model, orbit, tau, intervals, degree):
    mesh = Mesh.uniform(CollocationOptions(intervals, degree))
    system = CollocationSystem(model, mesh)
    u, _ = orbit_at_tau(system, remesh_vector(orbit.mesh, mesh, orbit.vector()), tau)
    return Orbit.from_vector(mesh, u), system, u


def test_jacobian_is_exact(case):
    """Every column of the sparse Jacobian, including period and delay, vs central differences,
    at an orbit of amplitude ~0.011 rad (tanh and sin well away from linear) on an 8 x 3 mesh.
    The neutral model's phi''(t - 2 tau) input goes through its own code path."""
    fine = Mesh.uniform(CollocationOptions())
    u40, _ = orbit_at_amplitude(CollocationSystem(case.model, fine), case.hopf, 0.01)
    mesh = Mesh.uniform(CollocationOptions(8, 3))
    system = CollocationSystem(case.model, mesh)
    u = remesh_vector(fine, mesh, u40)
    _, jac = system.collocation(u)
    jac = jac.toarray()
    worst = 0.0
    for k in range(u.size):
        step = 1e-6 * max(1.0, abs(u[k]))
        e = np.zeros(u.size)
        e[k] = step
        plus, minus = system.collocation(u + e, False)[0], system.collocation(u - e, False)[0]
        worst = max(worst, float(np.max(np.abs(jac[:, k] - (plus - minus) / (2 * step)))))
    # the central-difference error itself (rounding / step): measured <= 5.2e-10 of max |J|
    assert worst <= 5e-9 * np.abs(jac).max(), worst / np.abs(jac).max()


def test_solver_order_is_a_symmetric_permutation_and_nearly_block_triangular(model, branch):
    """The Jacobian assembled in the solver order (issue 12: SuperLU's natural ordering of
    it replaces a minimum-degree ordering per factorisation) is the Jacobian with rows and
    columns permuted alike; apart from the periodic wrap (delayed arguments s - d < 0, at most
    the delays' share of the period back from s = 1), the border and each interval's end point
    (the first point of the next interval's block), no entry lies above the diagonal blocks of
    the intervals; and its LU solves the bordered system as a dense solve does."""
    from derive.numeric.sparse_lu import OrderedLU

    orbit = _orbit_near(branch, 0.118)
    system = CollocationSystem(model, orbit.mesh)
    u = orbit.vector()
    rows = (system.phase_row(u), np.eye(u.size)[-1])
    _, natural, _ = system.linearisation(u, rows)
    _, ordered, _ = system.linearisation(u, rows, solver_order=True)
    order = system.solver_order
    assert sorted(order) == list(range(u.size))
    dense = natural.tocsc().toarray()
    permuted = np.zeros_like(dense)
    permuted[np.ix_(order, order)] = dense
    assert np.array_equal(ordered.tocsc().toarray(), permuted)
    n, m = system.mesh.size, system.mesh.degree
    coo = ordered.tocsc()[:2 * n, :2 * n].tocoo()
    block_row, block_col = coo.row // (2 * m), coo.col // (2 * m)
    end_point = (block_col == block_row + 1) & (coo.col % (2 * m) % m == 0)
    above = (block_col > block_row) & ~end_point
    d_max = 2 * u[-1] / u[-2]  # the longest delay, 2 tau, as a share of the period
    wrap_cols = np.ceil(d_max * system.mesh.intervals + 1) * 2 * m
    assert above.any() and np.all(coo.col[above] >= 2 * n - wrap_cols)
    rhs = np.linspace(-1.0, 1.0, u.size)
    x = OrderedLU(ordered.tocsc(), order, system.solver_inverse).solve(rhs)
    assert np.allclose(x, np.linalg.solve(dense, rhs), rtol=1e-9, atol=1e-12)


def test_newton_converges_quadratically(model, branch):
    orbit = _orbit_near(branch, 0.118)
    mesh = Mesh.uniform(CollocationOptions(40, 4))
    system = CollocationSystem(model, mesh)
    u = orbit.vector()
    u[-1] += 2e-4  # move tau: the orbit must be re-found
    u, its = orbit_at_tau(system, u, u[-1], tol=1e-13)
    res, _ = system.collocation(u, False)
    assert its <= 6  # measured 4
    assert np.max(np.abs(res)) < 3e-14  # measured 2.7e-15


@pytest.mark.parametrize("degree", [3, 4])
def test_mesh_convergence_order(model, hopf, branch, degree):
    """Near tau_c the amplitude error falls at least like N^-(m+1) (least-squares slope;
    measured 4.3 for m = 3, 5.05 for m = 4)."""
    tau = hopf.tau_c + 1e-3
    orbit = _orbit_near(branch, tau)
    converged, _, _ = _solve(model, orbit, tau, 120, 6)
    ns = np.arange(6, 33, 2) if degree == 4 else np.arange(6, 41, 2)
    errs = np.array([abs(_solve(model, orbit, tau, int(n), degree)[0].amplitude
                         / converged.amplitude - 1) for n in ns])
    slope = -np.polyfit(np.log(ns), np.log(errs), 1)[0]
    assert slope >= degree + 1, f"order {slope:.2f} < {degree + 1}"
    # the error constant stays bounded (no lower-order component; measured ratio 0.51, 1.56)
    scaled = errs * ns ** (degree + 1.0)
    assert scaled[len(ns) // 2:].max() <= 10 * scaled[: len(ns) // 2].max()


def test_default_mesh_is_converged(model, hopf, branch):
    """The (40, 4) amplitude and period vs (120, 6) at tau - tau_c = 1e-3, 5e-3 s (measured
    amplitude 2.9e-8, 4.9e-9; period 1.6e-9, 1.9e-9)."""
    for dtau in (1e-3, 5e-3):
        tau = hopf.tau_c + dtau
        orbit = _orbit_near(branch, tau)
        fine, _, _ = _solve(model, orbit, tau, 120, 6)
        coarse, _, _ = _solve(model, orbit, tau, 40, 4)
        assert abs(coarse.amplitude / fine.amplitude - 1) <= 3e-7, dtau
        assert abs(coarse.period / fine.period - 1) <= 2e-8, dtau


def test_floquet_multipliers(branch):
    """Trivial multiplier at 1 and stability of the supercritical branch (period < 5 s)."""
    compared = [p for p in branch.points[1:] if p.period <= 5.0]
    assert len(compared) >= 30
    for p in compared:
        assert p.trivial_error <= 1e-6, (p.tau, p.trivial_error)  # measured <= 2.1e-7
        assert p.floquet_reliable and p.stable and p.floquet_max < 1.0
    # the branch is born neutral: the non-trivial multiplier tends to 1 at the Hopf point
    first = [p.floquet_max for p in branch.points[1:6]]
    assert all(np.diff(first) < 0) and 1 - first[0] < 1.3e-3  # measured 1.3e-4


def test_floquet_of_zero_orbit_are_exponentials_of_roots(case):
    """At tau_c with zero amplitude the dominant multipliers are exp(lambda T) of the roots of
    the linearisation: the double 1 (trivial and critical pair) and the next, real root."""
    hopf = case.hopf
    mesh = Mesh.uniform(CollocationOptions(40, 4))
    system = CollocationSystem(case.model, mesh)
    u0, _ = hopf_start(mesh, hopf)
    mult = floquet_multipliers(system, u0)
    mult = mult[np.argsort(-np.abs(mult))]
    roots = rightmost_roots(case.model, hopf.tau_c, SpectralOptions(count=4))
    want = np.exp(roots[:3] * hopf.period)
    # measured |mu - 1| <= 3.4e-9 (retarded), 2.4e-8 (neutral); third <= 5.2e-13 absolute
    unit = 3e-7 if case.model.neutral else 3e-8
    assert np.all(np.abs(mult[:2] - 1) <= unit), mult[:3]
    assert np.all(np.abs(want[:2] - 1) <= 1e-13)
    assert abs(want[2].imag) == 0 and abs(mult[2] - want[2]) <= 5e-12, (mult[2], want[2])
    assert summarise_multipliers(mult).trivial_error <= unit


def test_branch_ends_at_the_saddles(case, model_branch):
    """Supercritical: the orbits born at tau_c are stable and grow until they reach the saddle
    equilibria of the saturated torque, where the period diverges; at the saddle one real root
    is unstable and a slightly stronger one stable (the saddle quantity < 0: attracting to the
    end)."""
    hopf = case.hopf
    branch = model_branch(case)
    pts = branch.points
    assert all(p.tau >= hopf.tau_c - 1e-12 for p in pts)
    assert all(p.stable and p.floquet_reliable for p in pts[1:6])
    saddle = branch.end.saddles[0]
    # (at 40 x 4 the longest orbits are under-resolved and may wander in period at constant
    # tau: delays_1_3_3 ends by "no convergence" after reaching 12.5 Hopf periods)
    far = max(pts, key=lambda p: p.period)
    assert far.period > 10 * hopf.period
    assert abs(far.amplitude / saddle - 1) <= 1e-5  # measured <= 7.1e-7
    lam_u, lam_s = branch.end.saddle_roots
    assert lam_u.imag == 0 and lam_s.imag == 0 and lam_u.real > 0 > lam_s.real
    assert lam_u.real + lam_s.real < 0


def test_model_values_through_the_buffers_are_casadis_own_and_each_call_its_own(model,
                                                                                 branch):
    """The mesh evaluators run on CasADi buffers bound to numpy arrays (issue 12): g and its
    gradient at the inputs of an orbit equal CasADi's own call of the same functions bit for
    bit; a result is a new array (a later evaluation, of this system or of another system of
    the same model and mesh size, leaves it as it was)."""
    import casadi as ca

    from derive.numeric.collocation import mesh_evaluators

    orbit = _orbit_near(branch, 0.118)
    system = CollocationSystem(model, orbit.mesh)
    other = CollocationSystem(model, orbit.mesh)
    u = orbit.vector()
    st = system._stencils(u[-2], u[-1])
    values = system._inputs(u, st)
    g_fn, jac_fn = mesh_evaluators(model, system.mesh.size)
    arg = ca.DM(np.vstack([values, np.full((1, values.shape[1]), u[-1])]))
    for gradient, fn in ((False, g_fn), (True, jac_fn)):
        own = np.asarray(fn(arg))
        got = system._model_values(values, u[-1], gradient)
        assert got.shape == own.shape
        assert np.array_equal(got, own)
        kept = got.copy()
        system._model_values(2.0 * values, 1.1 * u[-1], gradient)
        other._model_values(0.5 * values, 0.9 * u[-1], gradient)
        assert np.array_equal(got, kept)
    assert np.array_equal(other._model_values(values, u[-1], True),
                          system._model_values(values, u[-1], True))


def test_superlu_of_a_singular_matrix_raises():
    """A singular matrix: RuntimeError, as splu raises it (the corrector's "singular
    Jacobian")."""
    from derive.numeric.sparse_lu import CSCMatrix, superlu

    mat = CSCMatrix(np.array([1.0, 2.0, 2.0, 4.0]), np.array([0, 1, 0, 1], dtype=np.intc),
                    np.array([0, 2, 4], dtype=np.intc), (2, 2))
    with pytest.raises(RuntimeError, match="singular"):
        superlu(mat, "NATURAL")


@pytest.mark.parametrize("permc_spec", ["NATURAL", "MMD_AT_PLUS_A"])
def test_superlu_is_splus_own_factorisation(model, branch, permc_spec):
    """sparse_lu.superlu calls SuperLU as scipy's splu does (issue 12: without splu's
    checks, and without importing scipy.sparse): on a bordered Jacobian of the branch, in the
    solver order, the same permutations and bit for bit the same solution; a matrix not in
    the canonical int32 form goes through splu itself; SuperLU's module is the one scipy's
    own import uses."""
    import scipy.sparse.linalg as spla
    from scipy.sparse.linalg._dsolve import _superlu

    from derive.numeric.sparse_lu import superlu, superlu_module

    orbit = _orbit_near(branch, 0.118)
    system = CollocationSystem(model, orbit.mesh)
    u = orbit.vector()
    rows = (system.phase_row(u), np.linspace(0.5, 1.5, u.size))
    _, mat, _ = system.linearisation(u, rows, solver_order=True)
    rhs = np.linspace(-1.0, 1.0, u.size)
    own = spla.splu(mat.tocsc(), permc_spec=permc_spec, diag_pivot_thresh=0.1)
    lu = superlu(mat, permc_spec)
    assert superlu_module() is _superlu
    assert np.array_equal(lu.perm_c, own.perm_c) and np.array_equal(lu.perm_r, own.perm_r)
    assert np.array_equal(lu.solve(rhs), own.solve(rhs))
    wide = mat.tocsc()
    wide.indices = wide.indices.astype(np.int64)  # (the constructor would narrow them)
    wide.indptr = wide.indptr.astype(np.int64)
    assert np.array_equal(superlu(wide, permc_spec).solve(rhs), own.solve(rhs))
