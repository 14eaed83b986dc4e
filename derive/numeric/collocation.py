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
from typing import TYPE_CHECKING

import numpy as np

from derive.numeric.rhs import ModelFunctions
from derive.numeric.sparse_lu import CSCMatrix, superlu

if TYPE_CHECKING:
    import scipy.sparse as sps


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


@functools.lru_cache(maxsize=16)
def _derivative_basis(m: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The Lagrange basis on xi_j = j/m and its first and second derivatives as matrices
    acting on the powers c^0 .. c^m, c^0 .. c^(m-1) and c^0 .. c^(m-2): (m+1, m+1),
    (m, m+1) and (m-1, m+1) arrays (L_j(c) = sum_k coef[k, j] c^k, L_j'(c) = sum_k
    dcoef[k, j] c^k, ...)."""
    coef, _, _ = _reference_basis(m)
    k = np.arange(m + 1, dtype=float)[:, None]
    return coef, (k * coef)[1:], (k * (k - 1) * coef)[2:]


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
    def interval_points(self) -> tuple[np.ndarray, np.ndarray]:
        """The point indices of each interval's m + 1 points, (N, m + 1): unreduced (0..N m)
        and on the periodic mesh (N m -> 0)."""
        m = self.degree
        raw = np.arange(self.intervals)[:, None] * m + np.arange(m + 1)
        return raw, raw % self.size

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
        import scipy.sparse as sps

        n = cols.shape[0]
        rows = np.repeat(np.arange(n), cols.shape[1])
        return sps.csr_matrix((weights.ravel(), (rows, (cols % self.size).ravel())),
                              shape=(n, self.size))

    @functools.cached_property
    def collocation_stencil(self) -> tuple[np.ndarray, ...]:
        """:meth:`stencil` at the collocation points (undelayed), computed once."""
        s, _, _ = self.collocation
        return self.stencil(s)

    @functools.cached_property
    def operators(self) -> tuple[sps.csr_matrix, sps.csr_matrix]:
        """(E0, Dm): value and s-derivative at the collocation points, sparse (N m, N m)."""
        cols, w, dw, _ = self.collocation_stencil
        return self.periodic_matrix(cols, w), self.periodic_matrix(cols, dw)

    def evaluate(self, values: np.ndarray, s: np.ndarray) -> np.ndarray:
        """Profile (values at the N m points; or profiles, one a row) evaluated at s
        (periodic)."""
        cols, w, _, _ = self.stencil(np.asarray(s, dtype=float))
        return np.sum(values[..., cols % self.size] * w, axis=-1)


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
    """max |y(s)| of the piecewise polynomial profile (exact: roots of y' on each interval,
    all candidate intervals at once as the eigenvalues of their companion matrices)."""
    m = mesh.degree
    coef, _, _ = _reference_basis(m)
    samples = values.take(mesh.interval_points[1])  # (N, m+1)
    best = float(np.abs(samples).max())
    if m == 1 or best == 0.0:
        return best  # linear pieces: the maximum is at a mesh point
    # candidate intervals: those with a sample near the maximum (the profile between samples
    # cannot exceed them by more than a few per cent for a resolved orbit)
    cand = np.abs(samples).max(axis=1) >= 0.9 * best
    local = samples[cand] @ coef.T  # monomial coefficients in c, increasing powers
    deriv = local[:, 1:] * np.arange(1, m + 1)  # y'(c), degree m - 1
    lead = deriv[:, -1]
    regular = np.abs(lead) > 1e-12 * np.abs(deriv).max(axis=1)
    crit = []
    if m == 2:
        crit.append((-deriv[regular, 0] / lead[regular])[:, None])
    elif regular.any():
        # companion matrices of the monic y'/lead: eigenvalues = critical points
        mon = deriv[regular, :-1] / lead[regular, None]  # (K, m-1)
        comp = np.zeros((mon.shape[0], m - 1, m - 1))
        comp[:, 1:, :-1] = np.eye(m - 2)
        comp[:, :, -1] = -mon
        crit.append(np.linalg.eigvals(comp))
    points = [(local[regular], c) for c in crit]
    for j in np.nonzero(~regular)[0]:  # degenerate leading coefficient: one by one
        r = np.polynomial.Polynomial(deriv[j]).roots()
        points.append((local[j:j + 1], np.atleast_1d(r)[None, :]))
    for loc, c in points:
        c = np.where((np.abs(c.imag) < 1e-9) & (c.real >= 0.0) & (c.real <= 1.0), c.real, 0.0)
        val = np.zeros(c.shape)
        for a in loc.T[::-1]:  # Horner, highest power first
            val = val * c + a[:, None]
        if val.size:
            best = max(best, float(np.abs(val).max()))
    return best


def mesh_evaluators(model: ModelFunctions, n: int, expand: bool = True
                    ) -> tuple[object, object]:
    """(g, g with gradient) of the model over n points as CasADi functions of one
    (k + 1) x n matrix (the k inputs and tau as rows): one call, one conversion each way.
    With ``expand`` the expression is expanded over the n points (fastest to evaluate, some
    10 ms to build at n = 160); without, a CasADi map of the one-point function (built at
    once: for meshes that serve a few checks only).  Cached on the model (its ``_maps``)."""
    maps = model._maps
    key = ("mesh", n, expand)
    if key not in maps:
        import casadi as ca

        if expand:
            x = ca.SX.sym("x", len(model.layout) + 1, n)
            rows = ca.vertsplit(x)
            maps[key] = (ca.Function("g_mesh", [x], [model.accel.map(n)(*rows)]),
                         ca.Function("g_jac_mesh", [x], [model.jac_map(n)(*rows)]))
        else:
            z = ca.SX.sym("z", len(model.layout) + 1)
            parts = ca.vertsplit(z)
            maps[key] = (ca.Function("g_point", [z], [model.accel(*parts)]).map(n),
                         ca.Function("g_jac_point", [z], [model.accel_jac(*parts)]).map(n))
    return maps[key]


@dataclass(eq=False)
class CollocationSystem:
    """Residual and exact sparse Jacobian of the periodic collocation problem.

    Unknowns u = (phi_0..phi_{Nm-1}, psi_0..psi_{Nm-1}, T_p, tau).  Equations: 2 N m
    collocation equations followed by the phase condition.

    All inputs of the model are interpolated in one vectorised pass (:meth:`_stencils`); the
    model and its gradient are one CasADi call over the whole mesh; the Jacobian's CSC
    pattern depends only on which mesh interval each delayed argument falls in, so it is
    built once per such configuration and afterwards only its values are summed into place
    (``np.bincount`` over fixed slot indices).
    """

    model: ModelFunctions
    mesh: Mesh
    #: expand the model over the mesh for its evaluation (:func:`mesh_evaluators`)
    expand: bool = True

    def _split(self, u: np.ndarray) -> tuple[np.ndarray, np.ndarray, float, float]:
        n = self.mesh.size
        return u[:n], u[n:2 * n], float(u[2 * n]), float(u[2 * n + 1])

    @functools.cached_property
    def _layout(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(delay multiples n_j, component 0 = phi / 1 = psi, neutral flag) per input."""
        lay = self.model.layout
        mult = np.array([n for _, n in lay], dtype=float)
        comp = np.array([0 if kind == "x" else 1 for kind, _ in lay])
        neutral = np.array([kind == "w" for kind, _ in lay])
        return mult, comp, neutral

    @functools.cached_property
    def _distinct_delays(self) -> tuple[np.ndarray, np.ndarray]:
        """The distinct delay multiples and, per input, the index of its own."""
        mult, _, _ = self._layout
        uniq, which = np.unique(mult, return_inverse=True)
        return uniq, which

    @functools.cached_property
    def _stencil0(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        c0, w0, dw0, _ = self.mesh.collocation_stencil
        return c0 % self.mesh.size, w0, dw0

    @property
    def _stencil0_unreduced(self) -> np.ndarray:
        """The point indices of the undelayed stencils, not reduced modulo N m."""
        return self.mesh.collocation_stencil[0]

    @functools.cached_property
    def _rows(self) -> np.ndarray:
        n = self.mesh.size
        return np.repeat(np.arange(n), self.mesh.degree + 1).reshape(n, self.mesh.degree + 1)

    @functools.cached_property
    def _input_offsets(self) -> np.ndarray:
        """Per input, the offset of its component's values in u (0: phi, N m: psi), (k, 1, 1)."""
        _, comp, _ = self._layout
        return (comp * self.mesh.size)[:, None, None]

    def _stencils(self, period: float, tau: float) -> dict[str, np.ndarray]:
        """Interpolation of every input at s - d_j, d_j = n_j tau / T_p, in one pass.

        Returns arrays over (input j, collocation point i, stencil point): ``flat`` (the
        indices in u of the values each stencil combines), ``raw`` (the point indices,
        unreduced, 0..N m), ``back`` (periods shifted back, (k, n)),
        ``interval`` ((k, n)), ``w``/``dw``/``ddw`` the weights of the value, s-derivative
        and second s-derivative of the input (an input psi'(s - d)/T_p: the psi weights
        differentiated once and divided by T_p; ``ddw`` None when no input is neutral), and
        ``d`` the delays.
        """
        key = (period, tau)
        cache = self.__dict__.setdefault("_stencil_cache", {})
        if key in cache:
            return cache[key]
        mesh = self.mesh
        m = mesh.degree
        mult, _, neutral = self._layout
        s, _, _ = mesh.collocation
        d = mult * tau / period
        # one interpolation per distinct delay (the paper's 2 tau feeds phi and psi)
        uniq, which = self._distinct_delays
        raw = s[None, :] - (uniq * tau / period)[:, None]
        shift = np.floor(raw)
        sigma = raw - shift
        # sigma in [0, 1] (1 only by rounding): the interval index is at least 0
        i = np.minimum(np.searchsorted(mesh.breaks, sigma, side="right") - 1,
                       mesh.intervals - 1)
        h = mesh.widths.take(i)
        c = (sigma - mesh.breaks.take(i)) / h
        coef, dcoef, ddcoef = _derivative_basis(m)
        # c^0 .. c^m by a running product
        p = np.empty((*c.shape, m + 1))
        p[..., 0] = 1.0
        p[..., 1] = c
        for j in range(2, m + 1):
            np.multiply(p[..., j - 1], c, out=p[..., j])
        w = (p @ coef).take(which, axis=0)
        dw = ((p[..., :m] @ dcoef) / h[..., None]).take(which, axis=0)
        # second derivatives only for a neutral input (psi'(s - d) and its slope)
        ddw = (((p[..., :m - 1] @ ddcoef) / (h * h)[..., None])[which] if neutral.any()
               else None)
        i, shift = i.take(which, axis=0), shift.take(which, axis=0)
        if ddw is not None:
            # psi'(s - d)/T_p: value weights dw/T_p, derivative weights ddw/T_p
            w = np.where(neutral[:, None, None], dw / period, w)
            dw = np.where(neutral[:, None, None], ddw / period, dw)
        raw_table, cols_table = mesh.interval_points
        # (np.take: a plain gather, several times faster than fancy indexing here)
        out = {"flat": cols_table.take(i, axis=0) + self._input_offsets,
               "raw": raw_table.take(i, axis=0), "back": (-shift).astype(int),
               "interval": i, "w": w, "dw": dw, "ddw": ddw, "d": d}
        if len(cache) > 8:
            cache.clear()
        cache[key] = out
        return out

    def _inputs(self, u: np.ndarray, st: dict[str, np.ndarray]) -> np.ndarray:
        """Values of the k inputs at the collocation points: (k, N m)."""
        return np.einsum("kij,kij->ki", u.take(st["flat"]), st["w"])

    @functools.cached_property
    def _evaluators(self) -> tuple[tuple[object, np.ndarray, np.ndarray], ...]:
        """The CasADi functions of one (k + 1) x (N m) matrix (the inputs and tau) over the
        mesh (:func:`mesh_evaluators`: g, and g with its gradient, (k + 2) x (N m)), each as
        (the evaluation of its buffer, its argument array, its result array): CasADi reads
        and writes these numpy arrays in place (no conversion either way).  One per system,
        so two systems never share a buffer."""
        out = []
        for f in mesh_evaluators(self.model, self.mesh.size, self.expand):
            if not (f.sparsity_in(0).is_dense() and f.sparsity_out(0).is_dense()):
                raise ValueError("mesh evaluator with a sparse argument or result")
            buf, evaluate = f.buffer()
            arg = np.empty(f.nnz_in(0))
            res = np.empty(f.nnz_out(0))
            buf.set_arg(0, memoryview(arg))
            buf.set_res(0, memoryview(res))
            out.append((evaluate, arg, res, buf))
        return tuple(out)

    def _model_values(self, values: np.ndarray, tau: float, gradient: bool) -> np.ndarray:
        """g (1 x N m) or g with its gradient ((k + 2) x N m) at the inputs ``values`` (k x
        N m), a new array.  CasADi evaluates in place on the buffers of
        :attr:`_evaluators` (column-major: point by point)."""
        k, n = values.shape
        evaluate, arg, res, _ = self._evaluators[1 if gradient else 0]
        x = arg.reshape(n, k + 1)
        x[:, :-1] = values.T
        x[:, -1] = tau
        evaluate()
        return res.reshape(n, -1).T.copy()

    def residual(self, u: np.ndarray) -> np.ndarray:
        """The 2 N m collocation equations at u (no Jacobian)."""
        phi, psi, period, tau = self._split(u)
        c0, w0, dw0 = self._stencil0
        st = self._stencils(period, tau)
        g = self._model_values(self._inputs(u, st), tau, False)[0]
        phi0, psi0 = phi.take(c0), psi.take(c0)
        r0 = np.einsum("ij,ij->i", phi0, dw0) - period * np.einsum("ij,ij->i", psi0, w0)
        r1 = np.einsum("ij,ij->i", psi0, dw0) - period * g
        return np.concatenate([r0, r1])

    def collocation(self, u: np.ndarray, jacobian: bool = True,
                    extra_rows: tuple[np.ndarray, ...] = ()
                    ) -> tuple[np.ndarray, sps.csc_matrix | None]:
        """Collocation residual (2 N m) and its exact Jacobian w.r.t. u.

        The Jacobian, a ``scipy.sparse.csc_matrix``, has 2 N m + len(extra_rows) rows (the
        given dense rows appended: phase condition, arclength or fixed-tau equation) and
        2 N m + 2 columns.
        """
        if not jacobian:
            return self.residual(u), None
        res, jac, _ = self.linearisation(u, extra_rows)
        return res, jac.tocsc()

    def linearisation(self, u: np.ndarray, extra_rows: tuple[np.ndarray, ...] = (),
                      solver_order: bool = False
                      ) -> tuple[np.ndarray, CSCMatrix, np.ndarray]:
        """(residual, Jacobian as in :meth:`collocation` but a
        :class:`~derive.numeric.sparse_lu.CSCMatrix`, model gradient (k, N m)); with
        ``solver_order`` the Jacobian's rows and columns are in the order of
        :attr:`solver_order` (for :class:`~derive.numeric.sparse_lu.OrderedLU`)."""
        phi, psi, period, tau = self._split(u)
        c0, w0, dw0 = self._stencil0
        mult, comp, neutral = self._layout
        st = self._stencils(period, tau)
        stencil_values = u.take(st["flat"])
        values = np.einsum("kij,kij->ki", stencil_values, st["w"])
        out = self._model_values(values, tau, True)
        g, grads, gt = out[0], out[1:-1], out[-1]
        phi0, psi0 = phi.take(c0), psi.take(c0)
        ps0 = np.einsum("ij,ij->i", psi0, w0)
        r0 = np.einsum("ij,ij->i", phi0, dw0) - period * ps0
        r1 = np.einsum("ij,ij->i", psi0, dw0) - period * g
        # an input V = y(s - d), d = n tau / T_p: dV/dT_p = y'(s - d) d / T_p and
        # dV/dtau = -y'(s - d) d / tau; an input V = psi'(s - d)/T_p has the extra -V/T_p
        slope = np.einsum("kij,kij->ki", stencil_values, st["dw"])
        d = st["d"][:, None]
        dv_dT = slope * d / period - np.where(neutral[:, None], values / period, 0.0)
        dv_dtau = -slope * d / tau
        dr1_dT = -g - period * np.sum(grads * dv_dT, axis=0)
        dr1_dtau = -period * (gt + np.sum(grads * dv_dtau, axis=0))
        blocks = (dw0.ravel(), (-period * w0).ravel(), dw0.ravel(),
                  (-period * grads[:, :, None] * st["w"]).ravel(), -ps0, dr1_dT, dr1_dtau,
                  *extra_rows)
        jac = self._assemble(st, np.concatenate(blocks), len(extra_rows), solver_order)
        return np.concatenate([r0, r1]), jac, grads

    @functools.cached_property
    def solver_order(self) -> np.ndarray:
        """The position of each unknown (and of the equation of the same index) in the order
        the sparse LU factorises: interval by interval, the phi then the psi values of its
        points; T_p, tau (and the extra rows) last.  In this order the collocation rows of an
        interval act on its own points and, through the delays, on earlier ones: apart from
        the periodic wrap and the border the matrix is block lower triangular, and the
        variational system of the Floquet multipliers, which has no wrap, is block lower
        triangular, so SuperLU factorises it in its natural order without fill outside the
        diagonal blocks and without an ordering (the bordered Jacobian is still ordered by
        minimum degree: see :func:`derive.numeric.continuation._factor`)."""
        n, m = self.mesh.size, self.mesh.degree
        comp, q = np.divmod(np.arange(2 * n), n)
        return np.concatenate([(q // m) * 2 * m + comp * m + q % m, [2 * n, 2 * n + 1]])

    @functools.cached_property
    def solver_inverse(self) -> np.ndarray:
        """The unknown at each position of :attr:`solver_order`."""
        return np.argsort(self.solver_order)

    def _assemble(self, st: dict[str, np.ndarray], data: np.ndarray, extra: int,
                  solver_order: bool = False) -> CSCMatrix:
        """The CSC matrix of the COO values ``data`` (order of :meth:`_pattern`)."""
        indices, indptr, slots, nnz = self._pattern(st, extra, solver_order)
        n2 = 2 * self.mesh.size
        return CSCMatrix(np.bincount(slots, weights=data, minlength=nnz), indices, indptr,
                         (n2 + extra, n2 + 2))

    def _pattern_fixed(self, extra: int, solver_order: bool) -> tuple[np.ndarray, ...]:
        """The parts of :meth:`_pattern` that do not depend on the delays (cached on the
        system): the COO rows (in the solver order if asked), the linear CSC indices (column
        x rows) of the undelayed entries before and after the delayed block, and the column
        map (the solver order, or None)."""
        cache = self.__dict__.setdefault("_pattern_fixed_cache", {})
        if (extra, solver_order) not in cache:
            cache[extra, solver_order] = self._pattern_fixed_parts(extra, solver_order)
        return cache[extra, solver_order]

    def _pattern_fixed_parts(self, extra: int, solver_order: bool) -> tuple[np.ndarray, ...]:
        n = self.mesh.size
        c0, _, _ = self._stencil0
        _, comp, _ = self._layout
        rows = self._rows
        k = comp.size
        ar = np.arange(2 * n)
        r_all = np.concatenate([rows.ravel(), rows.ravel(), (n + rows).ravel(),
                                np.broadcast_to(n + rows, (k, *rows.shape)).ravel(),
                                ar, n + ar[:n]]
                               + [np.full(2 * n + 2, 2 * n + j) for j in range(extra)])
        head = np.concatenate([c0.ravel(), (n + c0).ravel(), (n + c0).ravel()])
        tail = np.concatenate([np.full(2 * n, 2 * n), np.full(n, 2 * n + 1)]
                              + [np.arange(2 * n + 2)] * extra)
        order = None
        if solver_order:
            order = self.solver_order
            r_all = np.concatenate([order[:2 * n], 2 * n + np.arange(extra)])[r_all]
            head, tail = order[head], order[tail]
        nrows = 2 * n + extra
        return r_all, head.astype(np.int64) * nrows, tail.astype(np.int64) * nrows, order

    def _pattern(self, st: dict[str, np.ndarray], extra: int, solver_order: bool = False
                 ) -> tuple[np.ndarray, np.ndarray, np.ndarray, int]:
        """CSC pattern and COO -> CSC slot map for the delayed intervals in ``st`` (rows and
        columns permuted to :attr:`solver_order` if asked)."""
        key = (st["interval"].tobytes(), extra, solver_order)
        cache = self.__dict__.setdefault("_pattern_cache", {})
        if key in cache:
            return cache[key]
        n = self.mesh.size
        r_all, head, tail, order = self._pattern_fixed(extra, solver_order)
        nrows = 2 * n + extra
        delayed = st["flat"].ravel()
        if order is not None:
            delayed = order.take(delayed)
        lin = np.concatenate([head, delayed.astype(np.int64) * nrows, tail])
        lin += r_all
        uniq, slots = _unique_inverse(lin, (2 * n + 2) * nrows)
        col, row = np.divmod(uniq, nrows)
        indices = row.astype(np.int32)
        indptr = np.searchsorted(col, np.arange(2 * n + 3)).astype(np.int32)
        if len(cache) > 32:
            cache.clear()
        cache[key] = (indices, indptr, slots, uniq.size)
        return cache[key]

    @functools.cached_property
    def _floquet_fixed(self) -> tuple[np.ndarray, ...]:
        """The parts of :meth:`_floquet_structure` that do not depend on the delays: the
        extended point indices of the undelayed entries, the component of every COO entry
        and its row in the solver order."""
        n = self.mesh.size
        m = self.mesh.degree
        e0 = (self._stencil0_unreduced + n).ravel()
        _, comp, _ = self._layout
        rows = np.repeat(np.arange(n), m + 1)
        k = comp.size
        r_all = np.concatenate([rows, rows, np.tile(n + rows, k), n + rows])
        cpart = np.concatenate([np.zeros(e0.size, int), np.ones(e0.size, int),
                                np.repeat(comp, n * (m + 1)), np.ones(e0.size, int)])
        return e0, cpart, self.solver_order[r_all]

    def _floquet_structure(self, st: dict[str, np.ndarray]) -> tuple:
        """Index structure of the variational system of :func:`floquet_multipliers` for the
        delayed intervals in ``st`` (cached like :meth:`_pattern`): the COO entries that act
        on the unknown profile on (0, 1] and those that act on the history (index arrays),
        the first history point, the number of history points
        per component, the CSC pattern of the profile block and the flat indices of the dense
        history block."""
        key = ("floquet", st["interval"].tobytes(), st["back"].tobytes())
        cache = self.__dict__.setdefault("_pattern_cache", {})
        if key in cache:
            return cache[key]
        n = self.mesh.size
        m = self.mesh.degree
        # extended point index: previous period 0..n, current period n..2n (n shared: s = 0;
        # the undelayed stencils' last interval ends at point n, s = 1)
        e0, cpart, r_all = self._floquet_fixed
        ext = np.concatenate([e0, e0, (st["raw"] + n * (1 - st["back"])[..., None]).ravel(),
                              e0])
        unknown = np.flatnonzero(ext > n)
        history = np.flatnonzero(ext <= n)
        # history points: from the first referenced previous-period interval start to point n
        hist_used = ext.take(history)
        first = int(hist_used.min()) if hist_used.size else n
        first -= first % m
        nh = n + 1 - first
        # rows and unknowns in the solver order (block lower triangular: no ordering needed)
        order = self.solver_order
        ucol = order.take(cpart.take(unknown) * n + ext.take(unknown) - n - 1)
        lin = ucol.astype(np.int64) * (2 * n) + r_all.take(unknown)
        uniq, slots = _unique_inverse(lin, 4 * n * n)
        col, row = np.divmod(uniq, 2 * n)
        pattern = (row.astype(np.int32),
                   np.searchsorted(col, np.arange(2 * n + 1)).astype(np.int32), slots, uniq.size)
        hflat = r_all.take(history) * (2 * nh) + cpart.take(history) * nh + hist_used - first
        if len(cache) > 32:
            cache.clear()
        cache[key] = (unknown, history, first, nh, pattern, hflat)
        return cache[key]

    @functools.cached_property
    def refined(self) -> CollocationSystem:
        """The same problem on the mesh with every interval halved (built once; it serves a
        few checks, so its model evaluators are not expanded over the mesh)."""
        b = self.mesh.breaks
        fine = Mesh(np.sort(np.concatenate([b, 0.5 * (b[1:] + b[:-1])])), self.mesh.degree)
        return CollocationSystem(self.model, fine, expand=False)

    def phase_row(self, reference: np.ndarray) -> np.ndarray:
        """Row of the integral phase condition int <y, y_ref'> ds (weights on phi, psi): the
        Gauss-Legendre sum of y(s_i) y_ref'(s_i), scattered onto the stencil points."""
        n = self.mesh.size
        c0, w0, dw0 = self._stencil0
        _, _, q = self.mesh.collocation
        out = np.zeros(2 * n + 2)
        for k in range(2):
            slope = np.einsum("ij,ij->i", reference[k * n:(k + 1) * n].take(c0), dw0)
            out[k * n:(k + 1) * n] = np.bincount(c0.ravel(), weights=(w0 * (q * slope)[:, None]
                                                                      ).ravel(), minlength=n)
        return out


def _unique_inverse(lin: np.ndarray, size: int) -> tuple[np.ndarray, np.ndarray]:
    """``np.unique(lin, return_inverse=True)`` for integers in 0 .. size - 1 (the linear CSC
    indices of a pattern, size = columns x rows): the sorted distinct values from a mark
    array and the inverse from a table of their positions, without np.unique's sort (the
    patterns change with the delays, and a sort of their ~10^4 entries took ~0.2 ms)."""
    mark = np.zeros(size, dtype=bool)
    mark[lin] = True
    uniq = np.flatnonzero(mark)
    position = np.empty(size, dtype=np.intp)
    position[uniq] = np.arange(uniq.size)
    return uniq, position.take(lin)


def floquet_multipliers(system: CollocationSystem, u: np.ndarray,
                        grads: np.ndarray | None = None) -> np.ndarray:
    """Floquet multipliers of a periodic orbit from the collocation system (monodromy).

    The linearised (variational) collocation equations on one period [0, 1] are written with
    the unknown profile on [0, 1] and the initial function on [-d_max, 0], represented on the
    previous period's mesh points.  Eliminating the profile gives the discretised monodromy
    operator, a square matrix mapping the initial function to the solution segment one
    period later; its eigenvalues are returned sorted by decreasing modulus.  ``grads``: the
    model gradient at u ((k, N m), from :meth:`CollocationSystem.linearisation`), to skip
    its re-evaluation.
    """
    mesh = system.mesh
    _, _, period, tau = system._split(u)
    n = mesh.size
    st = system._stencils(period, tau)
    if int(st["back"].max()) > 1:
        raise ValueError("the largest delay exceeds the period: history longer than one period")
    if grads is None:
        grads = system._model_values(system._inputs(u, st), tau, True)[1:-1]
    _, w0, dw0 = system._stencil0
    parts = system._floquet_structure(st)
    d_all = np.concatenate([dw0.ravel(), -period * w0.ravel(),
                            (-period * grads[:, :, None] * st["w"]).ravel(), dw0.ravel()])
    unknown, history, first, nh, (indices, indptr, slots, nnz), hflat = parts
    a_u = CSCMatrix(np.bincount(slots, weights=d_all.take(unknown), minlength=nnz), indices,
                    indptr, (2 * n, 2 * n))
    a_h = np.bincount(hflat, weights=d_all.take(history),
                      minlength=2 * n * 2 * nh).reshape(2 * n, 2 * nh)
    # a_u and the rows of a_h are in the solver order (block lower triangular)
    sol = superlu(a_u, "NATURAL").solve(-a_h)
    order = system.solver_order
    # new state = values at the history points shifted by one period: point p -> p + n; the
    # point s = 0 itself (p = first + nh - 1 -> n) belongs to the history
    shifted = np.arange(first, n + 1) + n  # extended indices n + first .. 2n
    monodromy = np.zeros((2 * nh, 2 * nh))
    later = shifted > n
    for c in range(2):
        monodromy[c * nh + np.nonzero(later)[0]] = sol[order[c * n + shifted[later] - n - 1]]
        monodromy[c * nh + np.nonzero(~later)[0], c * nh + nh - 1] = 1.0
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
    idx = mesh.interval_points[1]
    h = mesh.widths
    dm = []
    for vals in (phi, psi / omega):
        lead = (vals.take(idx) @ coef.T)[:, m]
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
    return remesh_vectors(old, new, u)[0]


def remesh_vectors(old: Mesh, new: Mesh, *vectors: np.ndarray) -> tuple[np.ndarray, ...]:
    """Orbit or tangent vectors on ``old`` re-interpolated onto ``new`` (one interpolation
    stencil for all their profiles)."""
    n = old.size
    profiles = old.evaluate(np.array([v[k * n:(k + 1) * n] for v in vectors for k in (0, 1)]),
                            new.points[:-1])
    return tuple(np.concatenate([profiles[2 * i], profiles[2 * i + 1], v[2 * n:]])
                 for i, v in enumerate(vectors))
