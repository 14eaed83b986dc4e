"""Collocation of periodic orbits: exact Jacobian, mesh convergence, Floquet multipliers."""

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
from derive.numeric.continuation import orbit_at_tau


def _orbit_near(branch, tau):
    return min(branch.points[1:], key=lambda p: abs(p.tau - tau)).orbit


def _solve(model, orbit, tau, intervals, degree):
    mesh = Mesh.uniform(CollocationOptions(intervals, degree))
    system = CollocationSystem(model, mesh)
    u, _ = orbit_at_tau(system, remesh_vector(orbit.mesh, mesh, orbit.vector()), tau)
    return Orbit.from_vector(mesh, u), system, u


def test_jacobian_is_exact(model, branch):
    """Every column of the sparse Jacobian, including period and delay, vs central differences."""
    orbit = _orbit_near(branch, 0.1215)
    mesh = Mesh.uniform(CollocationOptions(8, 3))
    system = CollocationSystem(model, mesh)
    u = remesh_vector(orbit.mesh, mesh, orbit.vector())
    _, jac = system.collocation(u)
    jac = jac.toarray()
    for k in range(u.size):
        step = 1e-6 * max(1.0, abs(u[k]))
        e = np.zeros(u.size)
        e[k] = step
        plus, minus = system.collocation(u + e, False)[0], system.collocation(u - e, False)[0]
        fd = (plus - minus) / (2 * step)
        assert np.allclose(jac[:, k], fd, rtol=1e-6, atol=1e-6 * np.abs(jac).max()), k


def test_newton_converges_quadratically(model, branch):
    orbit = _orbit_near(branch, 0.118)
    mesh = Mesh.uniform(CollocationOptions(40, 4))
    system = CollocationSystem(model, mesh)
    u = orbit.vector()
    u[-1] += 2e-4  # move tau: the orbit must be re-found
    u, its = orbit_at_tau(system, u, u[-1], tol=1e-13)
    res, _ = system.collocation(u, False)
    assert its <= 6
    assert np.max(np.abs(res)) < 1e-12


@pytest.mark.parametrize("degree", [3, 4])
def test_mesh_convergence_order(model, hopf, branch, degree):
    """Near tau_c the amplitude error falls at least like N^-(m+1) (least-squares slope)."""
    tau = hopf.tau_c + 1e-3
    orbit = _orbit_near(branch, tau)
    converged, _, _ = _solve(model, orbit, tau, 120, 6)
    ns = np.arange(6, 33, 2) if degree == 4 else np.arange(6, 41, 2)
    errs = np.array([abs(_solve(model, orbit, tau, int(n), degree)[0].amplitude
                         / converged.amplitude - 1) for n in ns])
    slope = -np.polyfit(np.log(ns), np.log(errs), 1)[0]
    assert slope >= degree + 1, f"order {slope:.2f} < {degree + 1}"
    # the error constant stays bounded (no lower-order component)
    scaled = errs * ns ** (degree + 1.0)
    assert scaled[len(ns) // 2:].max() <= 10 * scaled[: len(ns) // 2].max()


def test_default_mesh_is_converged(model, hopf, branch):
    """The (40, 4) amplitude and period are within 1e-6 relative of the converged ones."""
    for dtau in (1e-3, 5e-3):
        tau = hopf.tau_c + dtau
        orbit = _orbit_near(branch, tau)
        fine, _, _ = _solve(model, orbit, tau, 120, 6)
        coarse, _, _ = _solve(model, orbit, tau, 40, 4)
        assert abs(coarse.amplitude / fine.amplitude - 1) <= 1e-6
        assert abs(coarse.period / fine.period - 1) <= 1e-6


def test_floquet_multipliers(model, branch):
    """Trivial multiplier at 1 and stability of the supercritical branch (period < 5 s)."""
    for p in branch.points[1:]:
        if p.period > 5.0:
            break
        assert p.trivial_error <= 1e-6, (p.tau, p.trivial_error)
        assert p.stable and p.floquet_max < 1.0
    # the branch is born neutral: the non-trivial multiplier tends to 1 at the Hopf point
    first = [p.floquet_max for p in branch.points[1:6]]
    assert all(np.diff(first) < 0) and 1 - first[0] < 1e-2


def test_floquet_of_zero_orbit_are_exponentials_of_roots(model, hopf, params):
    """At tau_c with zero amplitude the multipliers are exp(lambda T) of the roots (8)."""
    from derive.numeric.continuation import hopf_start
    from derive.numeric.linear import rightmost_roots

    mesh = Mesh.uniform(CollocationOptions(40, 4))
    system = CollocationSystem(model, mesh)
    u0, _ = hopf_start(mesh, hopf)
    mult = floquet_multipliers(system, u0)
    roots = rightmost_roots(params, hopf.tau_c)
    want = np.exp(roots[2:5] * hopf.period)  # after the critical pair
    for z in want:
        assert np.min(np.abs(mult - z)) <= 1e-6 * max(abs(z), 1e-3)
    summary = summarise_multipliers(mult)
    assert summary.trivial_error < 1e-6
