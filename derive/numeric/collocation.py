"""Periodic orbits of the full nonlinear DDE by piecewise-polynomial orthogonal collocation.

Time is rescaled to s = t / T_p in [0, 1] with the period T_p (s) an unknown, so a delay n tau
becomes d_n = n tau / T_p.  With y = (phi, psi), psi = phi' (rad/s), the periodic
boundary-value problem is

    phi'(s) = T_p psi(s),
    psi'(s) = T_p g(y_1(s), ..., y_k(s); tau),

with the inputs y_j of the model's layout (:mod:`derive.numeric.rhs`): phi(s - d_n),
psi(s - d_n) or, for delayed acceleration feedback (neutral), psi'(s - d_n)/T_p; for the
paper's model g(phi(s), phi(s - d_1), phi(s - d_2), psi(s - d_2); tau).  The profile is
continuous and piecewise polynomial of degree m on N intervals (m + 1 equidistant
representation points per interval, the last point of the period identified with the first),
the equations are imposed at the m Gauss-Legendre points of every interval, and one integral
phase condition

    int_0^1 <y(s), y_ref'(s)> ds = 0

removes the time-shift invariance.  Delayed values y(s - d) are interpolated on the periodic
mesh (s - d taken modulo 1).  The dependence of the delayed values on T_p and tau through
d_n = n tau/T_p enters the Jacobian exactly (via y'(s - d), and psi'' for a neutral input); the
model and all its derivatives come from CasADi, the (linear) interpolation and differentiation
operators are sparse matrices.  This is the discretisation of DDE-BIFTOOL's ``psol`` with
Gauss-Legendre collocation points, so at equal mesh the two give the same discrete solution.
For a neutral input the derivative of the piecewise polynomial is taken inside its interval
(the profile is only continuous at the breaks), as in collocation codes for neutral DDEs.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sps
import scipy.sparse.linalg as spla

from derive.numeric.rhs import ModelFunctions


@dataclass(frozen=True)
class CollocationOptions:
    """Discretisation of one periodic orbit.

    Attributes:
        intervals: number N of mesh intervals on one period.
        degree: polynomial degree m on each interval (m Gauss-Legendre collocation points).
    """

    intervals: int = 40
    degree: int = 4

    def __post_init__(self) -> None:
        if self.intervals < 2:
            raise ValueError(f"intervals must be >= 2, got {self.intervals}")
        if not 1 <= self.degree <= 10:
            raise ValueError(f"degree must be in 1..10, got {self.degree}")


@functools.lru_cache(maxsize=16)
def _reference_basis(m: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Monomial coefficients of the Lagrange basis on xi_j = j/m, and Gauss-Legendre rule.

    Returns (coef, gauss_nodes, gauss_weights) with L_j(c) = sum_k coef[k, j] c^k on [0, 1].
    """
    xi = np.arange(m + 1) / m
    vander = np.vander(xi, m + 1, increasing=True)  # V[j, k] = xi_j^k
    coef = np.linalg.inv(vander)  # columns: basis functions
    g, w = np.polynomial.legendre.leggauss(m)
    return coef, 0.5 * (g + 1.0), 0.5 * w


def _basis(m: int, c: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Lagrange basis values, first and second c-derivatives at local coordinates c: three
    (n, m+1) arrays."""
    coef, _, _ = _reference_basis(m)
    k = np.arange(m + 1)
    powers = c[:, None] ** k[None, :]
    dpowers = np.zeros_like(powers)
    dpowers[:, 1:] = k[None, 1:] * c[:, None] ** (k[1:] - 1)[None, :]
    ddpowers = np.zeros_like(powers)
    if m >= 2:
        ddpowers[:, 2:] = (k[2:] * (k[2:] - 1))[None, :] * c[:, None] ** (k[2:] - 2)[None, :]
    return powers @ coef, dpowers @ coef, ddpowers @ coef


@dataclass(frozen=True)
class Mesh:
    """A mesh on [0, 1]: interval breaks and the polynomial degree.

    Point p = i m + j (0 <= j <= m) is s = breaks[i] + (breaks[i+1] - breaks[i]) j / m; on the
    periodic mesh point N m is identified with point 0, so there are N m distinct points.
    """

    breaks: np.ndarray
    degree: int

    @staticmethod
    def uniform(options: CollocationOptions) -> Mesh:
        return Mesh(np.linspace(0.0, 1.0, options.intervals + 1), options.degree)

    @property
    def intervals(self) -> int:
        return self.breaks.size - 1

    @property
    def size(self) -> int:
        """Number of distinct points of the periodic mesh, N m."""
        return self.intervals * self.degree

    @functools.cached_property
    def widths(self) -> np.ndarray:
        return np.diff(self.breaks)

    @functools.cached_property
    def points(self) -> np.ndarray:
        """s of the N m + 1 points (including s = 1)."""
        m = self.degree
        local = np.arange(m) / m
        s = (self.breaks[:-1, None] + self.widths[:, None] * local[None, :]).ravel()
        return np.append(s, 1.0)

    @functools.cached_property
    def collocation(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(s, interval index, quadrature weight h_i w_k) of the N m Gauss-Legendre points."""
        _, g, w = _reference_basis(self.degree)
        s = (self.breaks[:-1, None] + self.widths[:, None] * g[None, :]).ravel()
        idx = np.repeat(np.arange(self.intervals), self.degree)
        q = (self.widths[:, None] * w[None, :]).ravel()
        return s, idx, q

    def locate(self, sigma: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Interval index and local coordinate in [0, 1] of points sigma in [0, 1]."""
        i = np.clip(np.searchsorted(self.breaks, sigma, side="right") - 1, 0, self.intervals - 1)
        return i, (sigma - self.breaks[i]) / self.widths[i]

    def stencil(self, s: np.ndarray, delay: float = 0.0, second: bool = False
                ) -> tuple[np.ndarray, ...]:
        """Interpolation at s - delay on the periodic mesh.

        Returns (cols, values, slopes, periods): cols (n, m+1) point indices in 0..N m
        (not yet reduced modulo N m), Lagrange weights for y(s - delay) and for its
        s-derivative, and the integer number of periods the argument was shifted back by
        (0 inside [0, 1), 1 if s - delay < 0, ...).  With ``second`` the weights of the
        second s-derivative are appended.
        """
        raw = s - delay
        shift = np.floor(raw)
        sigma = raw - shift
        i, c = self.locate(sigma)
        m = self.degree
        cols = i[:, None] * m + np.arange(m + 1)[None, :]
        values, dvalues, ddvalues = _basis(m, c)
        h = self.widths[i][:, None]
        out = (cols, values, dvalues / h, (-shift).astype(int))
        return (*out, ddvalues / h**2) if second else out

    def periodic_matrix(self, cols: np.ndarray, weights: np.ndarray) -> sps.csr_matrix:
        """Sparse (n, N m) matrix of a stencil on the periodic mesh."""
        n = cols.shape[0]
        rows = np.repeat(np.arange(n), cols.shape[1])
        return sps.csr_matrix((weights.ravel(), (rows, (cols % self.size).ravel())),
                              shape=(n, self.size))

    @functools.cached_property
    def operators(self) -> tuple[sps.csr_matrix, sps.csr_matrix]:
        """(E0, Dm): value and s-derivative at the collocation points, sparse (N m, N m)."""
        s, _, _ = self.collocation
        cols, w, dw, _ = self.stencil(s)
        return self.periodic_matrix(cols, w), self.periodic_matrix(cols, dw)

    def evaluate(self, values: np.ndarray, s: np.ndarray) -> np.ndarray:
        """Profile (values at the N m points) evaluated at s (periodic)."""
        cols, w, _, _ = self.stencil(np.asarray(s, dtype=float))
        return np.sum(values[cols % self.size] * w, axis=1)


@dataclass(frozen=True)
class Orbit:
    """One periodic solution of the discretised problem.

    Attributes:
        mesh: the mesh on [0, 1].
        phi, psi: profile values (rad, rad/s) at the N m distinct mesh points.
        period: T_p (s).
        tau: the delay tau (s).
    """

    mesh: Mesh
    phi: np.ndarray
    psi: np.ndarray
    period: float
    tau: float

    def vector(self) -> np.ndarray:
        return np.concatenate([self.phi, self.psi, [self.period, self.tau]])

    @staticmethod
    def from_vector(mesh: Mesh, u: np.ndarray) -> Orbit:
        n = mesh.size
        return Orbit(mesh, u[:n].copy(), u[n:2 * n].copy(), float(u[2 * n]), float(u[2 * n + 1]))

    @property
    def amplitude(self) -> float:
        return profile_max_abs(self.mesh, self.phi)


def profile_max_abs(mesh: Mesh, values: np.ndarray) -> float:
    """max |y(s)| of the piecewise polynomial profile (exact: roots of y' on each interval)."""
    m = mesh.degree
    coef, _, _ = _reference_basis(m)
    n_int = mesh.intervals
    idx = np.arange(n_int)[:, None] * m + np.arange(m + 1)[None, :]
    local = values[idx % mesh.size] @ coef.T  # (N, m+1) monomial coefficients in c
    samples = np.abs(values[idx % mesh.size])  # (N, m+1)
    best = float(samples.max())
    # candidate intervals: those with a sample near the maximum (the profile between samples
    # cannot exceed them by more than a few per cent for a resolved orbit)
    for i in np.nonzero(samples.max(axis=1) >= 0.9 * best)[0]:
        poly = np.polynomial.Polynomial(local[i])
        crit = poly.deriv().roots()
        crit = crit[np.abs(crit.imag) < 1e-9].real
        crit = crit[(crit >= 0.0) & (crit <= 1.0)]
        if crit.size:
            best = max(best, float(np.max(np.abs(poly(crit)))))
    return best


@dataclass(eq=False)
class CollocationSystem:
    """Residual and exact sparse Jacobian of the periodic collocation problem.

    Unknowns u = (phi_0..phi_{Nm-1}, psi_0..psi_{Nm-1}, T_p, tau).  Equations: 2 N m
    collocation equations followed by the phase condition.
    """

    model: ModelFunctions
    mesh: Mesh

    def _split(self, u: np.ndarray) -> tuple[np.ndarray, np.ndarray, float, float]:
        n = self.mesh.size
        return u[:n], u[n:2 * n], float(u[2 * n]), float(u[2 * n + 1])

    def _inputs(self, period: float, tau: float) -> list[tuple[int, np.ndarray, np.ndarray,
                                                             np.ndarray, np.ndarray, float]]:
        """Per input of the layout: (component 0 = phi / 1 = psi, cols, weights of the value,
        weights of its s-derivative, of its second s-derivative, delay d = n tau / T_p).

        An input phi''(t - n tau) is psi'(s - d)/T_p: its value weights are the slope weights
        of psi divided by T_p (its derivative weights are then those of psi''/T_p).
        """
        s, _, _ = self.mesh.collocation
        out = []
        for kind, n in self.model.layout:
            d = n * tau / period
            cols, w, dw, _, ddw = self.mesh.stencil(s, d, second=True)
            cols = cols % self.mesh.size
            if kind == "w":
                out.append((1, cols, dw / period, ddw / period, ddw, d))
            else:
                out.append((0 if kind == "x" else 1, cols, w, dw, ddw, d))
        return out

    def collocation(self, u: np.ndarray, jacobian: bool = True,
                    extra_rows: tuple[np.ndarray, ...] = ()
                    ) -> tuple[np.ndarray, sps.csc_matrix | None]:
        """Collocation residual (2 N m) and its exact Jacobian w.r.t. u.

        The Jacobian has 2 N m + len(extra_rows) rows (the given dense rows appended: phase
        condition, arclength or fixed-tau equation) and 2 N m + 2 columns, assembled once
        from COO triplets.
        """
        n = self.mesh.size
        phi, psi, period, tau = self._split(u)
        comp = (phi, psi)
        c0, w0, dw0 = self._stencil0
        inputs = self._inputs(period, tau)
        values = [np.sum(comp[k][cols] * w, axis=1) for k, cols, w, _, _, _ in inputs]
        out = self.model.eval_with_derivatives(*values, tau)
        g, grads, gt = out[0], out[1:-1], out[-1]
        ps0 = np.sum(psi[c0] * w0, axis=1)
        r0 = np.sum(phi[c0] * dw0, axis=1) - period * ps0
        r1 = np.sum(psi[c0] * dw0, axis=1) - period * g
        res = np.concatenate([r0, r1])
        if not jacobian:
            return res, None
        # an input V = y(s - d), d = n tau / T_p: dV/dT_p = y'(s - d) d / T_p and
        # dV/dtau = -y'(s - d) d / tau; an input V = psi'(s - d)/T_p has the extra -V/T_p
        dv_dT = np.zeros((len(inputs), n))
        dv_dtau = np.zeros((len(inputs), n))
        for j, (k, cols, _, dw, _, d) in enumerate(inputs):
            if d == 0.0:
                continue
            slope = np.sum(comp[k][cols] * dw, axis=1)
            dv_dT[j] = slope * d / period
            dv_dtau[j] = -slope * d / tau
            if self.model.layout[j][0] == "w":
                dv_dT[j] -= values[j] / period
        dr1_dT = -g - period * np.sum(grads * dv_dT, axis=0)
        dr1_dtau = -period * (gt + np.sum(grads * dv_dtau, axis=0))
        rows = self._rows
        mT = -period
        blocks_r = [rows, rows, n + rows]
        blocks_c = [c0, n + c0, n + c0]
        blocks_d = [dw0, mT * w0, dw0]
        for j, (k, cols, w, _, _, _) in enumerate(inputs):
            blocks_r.append(n + rows)
            blocks_c.append(k * n + cols)
            blocks_d.append(mT * grads[j][:, None] * w)
        ar = np.arange(2 * n)
        full = np.arange(2 * n + 2)
        r_all = np.concatenate([b.ravel() for b in blocks_r] + [ar, n + ar[:n]]
                               + [np.full(2 * n + 2, 2 * n + k) for k in range(len(extra_rows))])
        c_all = np.concatenate([b.ravel() for b in blocks_c]
                               + [np.full(2 * n, 2 * n), np.full(n, 2 * n + 1)]
                               + [full] * len(extra_rows))
        d_all = np.concatenate([b.ravel() for b in blocks_d] + [-ps0, dr1_dT, dr1_dtau]
                               + list(extra_rows))
        jac = sps.csc_matrix((d_all, (r_all, c_all)),
                             shape=(2 * n + len(extra_rows), 2 * n + 2))
        return res, jac

    @functools.cached_property
    def _stencil0(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        s, _, _ = self.mesh.collocation
        c0, w0, dw0, _ = self.mesh.stencil(s)
        return c0 % self.mesh.size, w0, dw0

    @functools.cached_property
    def _rows(self) -> np.ndarray:
        n = self.mesh.size
        return np.repeat(np.arange(n), self.mesh.degree + 1).reshape(n, self.mesh.degree + 1)

    def phase_row(self, reference: np.ndarray) -> np.ndarray:
        """Row of the integral phase condition int <y, y_ref'> ds (weights on phi, psi)."""
        mesh = self.mesh
        phi_r, psi_r, _, _ = self._split(reference)
        e0, dm = mesh.operators
        _, _, q = mesh.collocation
        a = e0.T @ (q * (dm @ phi_r))
        b = e0.T @ (q * (dm @ psi_r))
        return np.concatenate([a, b, [0.0, 0.0]])


def floquet_multipliers(system: CollocationSystem, u: np.ndarray) -> np.ndarray:
    """Floquet multipliers of a periodic orbit from the collocation system (monodromy).

    The linearised (variational) collocation equations on one period [0, 1] are written with
    the unknown profile on [0, 1] and the initial function on [-d_max, 0], represented on the
    previous period's mesh points.  Eliminating the profile gives the discretised monodromy
    operator, a square matrix mapping the initial function to the solution segment one
    period later; its eigenvalues are returned sorted by decreasing modulus.
    """
    mesh = system.mesh
    phi, psi, period, tau = system._split(u)
    n = mesh.size
    m = mesh.degree
    s, _, _ = mesh.collocation
    cols0, w0, dw0, _ = mesh.stencil(s)
    comp = (phi, psi)
    delayed = []  # (component, cols, value weights, periods back) per input
    for kind, k in system.model.layout:
        c, w, dw, back = mesh.stencil(s, k * tau / period)
        if kind == "w":
            delayed.append((1, c, dw / period, back))
        else:
            delayed.append((0 if kind == "x" else 1, c, w, back))
    if max(int(b.max()) for _, _, _, b in delayed) > 1:
        raise ValueError("the largest delay exceeds the period: history longer than one period")
    values = [np.sum(comp[k][c % n] * w, axis=1) for k, c, w, _ in delayed]
    grads = system.model.eval_with_derivatives(*values, tau)[1:-1]
    # extended point index: previous period 0..n, current period n..2n (n shared: s = 0)
    nz = 2 * n + 1

    def ext(cols: np.ndarray, back: np.ndarray) -> np.ndarray:
        return cols + n * (1 - back[:, None])

    zero = np.zeros(n, dtype=int)
    rows = np.repeat(np.arange(n), m + 1)

    def mat(cols: np.ndarray, w: np.ndarray) -> sps.csr_matrix:
        return sps.csr_matrix((w.ravel(), (rows, cols.ravel())), shape=(n, nz))

    ce0 = ext(cols0, zero)
    E0, D0 = mat(ce0, w0), mat(ce0, dw0)
    lin = [sps.csr_matrix((n, nz)), sps.csr_matrix((n, nz))]  # sum_j g_j E_j on phi, psi
    for (k, c, w, back), gj in zip(delayed, grads, strict=True):
        lin[k] = lin[k] + sps.diags(gj) @ mat(ext(c, back), w)
    top = sps.hstack([D0, -period * E0])
    bot = sps.hstack([-period * lin[0], D0 - period * lin[1]])
    big = sps.vstack([top, bot]).tocsc()
    # history points: from the first referenced previous-period interval start to point n
    hist_cols = np.concatenate([ext(c, b).ravel() for _, c, _, b in delayed])
    hist_cols = hist_cols[hist_cols <= n]
    first = int(hist_cols.min()) if hist_cols.size else n
    first -= first % m
    hist = np.arange(first, n + 1)
    unknown = np.arange(n + 1, nz)
    sel_h = np.concatenate([hist, nz + hist])
    sel_u = np.concatenate([unknown, nz + unknown])
    a_u = big[:, sel_u]
    a_h = big[:, sel_h].toarray()
    sol = spla.splu(a_u.tocsc()).solve(-a_h)  # profile on (0, 1] for each history vector
    # new state = values at the history points shifted by one period: index p + n
    new = hist + n
    full_rows = []
    for comp in range(2):
        for p in new:
            if p == n:  # the point s = 0 itself belongs to the history
                row = np.zeros(sel_h.size)
                row[comp * hist.size + (hist.size - 1)] = 1.0
            else:
                row = sol[comp * unknown.size + (p - n - 1)]
            full_rows.append(row)
    monodromy = np.array(full_rows)
    mult = np.linalg.eigvals(monodromy)
    return mult[np.argsort(-np.abs(mult))]


@dataclass(frozen=True)
class FloquetSummary:
    """Stability of an orbit from its multipliers.

    Attributes:
        trivial_error: |mu_trivial - 1| for the multiplier closest to 1.
        max_nontrivial: the largest modulus among the other multipliers.
        stable: max_nontrivial < 1.
    """

    trivial_error: float
    max_nontrivial: float
    stable: bool


def summarise_multipliers(mult: np.ndarray) -> FloquetSummary:
    k = int(np.argmin(np.abs(mult - 1.0)))
    rest = np.delete(mult, k)
    mx = float(np.max(np.abs(rest))) if rest.size else 0.0
    return FloquetSummary(float(abs(mult[k] - 1.0)), mx, mx < 1.0)


def adapted_mesh(mesh: Mesh, phi: np.ndarray, psi: np.ndarray, omega: float,
                 floor: float = 0.02) -> Mesh:
    """A mesh with the same N and m equidistributing the estimated error of the profile.

    As in AUTO and DDE-BIFTOOL: the m-th derivative is constant on each interval; its jumps
    between neighbouring intervals estimate the (m+1)-th derivative, and the new breaks
    equidistribute int |y^(m+1)|^(1/(m+1)) ds (psi scaled by 1/omega; a floor of ``floor``
    times the mean density keeps every part of the orbit resolved).
    """
    m = mesh.degree
    n_int = mesh.intervals
    coef, _, _ = _reference_basis(m)
    idx = np.arange(n_int)[:, None] * m + np.arange(m + 1)[None, :]
    h = mesh.widths
    dm = []
    for vals in (phi, psi / omega):
        lead = (vals[idx % mesh.size] @ coef.T)[:, m]
        dm.append(math.factorial(m) * lead / h**m)
    dm = np.array(dm)  # (2, N)
    jump = (np.roll(dm, -1, axis=1) - dm) / (0.5 * (h + np.roll(h, -1)))  # at right ends
    a = 0.5 * (np.abs(jump) + np.abs(np.roll(jump, 1, axis=1)))
    dens = np.max(a, axis=0) ** (1.0 / (m + 1))
    mean = float(np.sum(dens * h))
    if not np.isfinite(mean) or mean <= 0:
        return mesh
    dens = np.maximum(dens, floor * mean)
    cum = np.concatenate([[0.0], np.cumsum(dens * h)])
    targets = np.linspace(0.0, cum[-1], n_int + 1)
    breaks = np.interp(targets, cum, mesh.breaks)
    breaks[0], breaks[-1] = 0.0, 1.0
    return Mesh(breaks, m)


def remesh_vector(old: Mesh, new: Mesh, u: np.ndarray) -> np.ndarray:
    """An orbit (or tangent) vector on ``old`` re-interpolated onto ``new``."""
    n = old.size
    s = new.points[:-1]
    return np.concatenate([old.evaluate(u[:n], s), old.evaluate(u[n:2 * n], s), u[2 * n:]])
