"""Linear stability of the zero equilibrium: characteristic roots and the Hopf point.

The linearisation is taken from the CasADi right-hand side (exact Jacobian at phi = 0,
:func:`derive.numeric.rhs.linear_coefficients`), written as the first-order system
y = (phi, phi'), y'(t) = sum_n A_n y(t - n tau) [+ sum_n B_n y'(t - n tau) when the model
feeds back the delayed acceleration], whose characteristic function is the determinant

    chi(lambda) = det(lambda I - sum_n (A_n + lambda B_n) e^{-n lambda tau}).

For the paper's model (delays tau and 2 tau) it is

    chi(lambda) = lambda^2 - c0 - c1 e^{-lambda tau} - (c2 + c3 lambda) e^{-2 lambda tau},

equation (8) with c0 = a + b, c1 = -F k_f r_0, c2 = -P, c3 = -D (here obtained numerically,
not typed in).  Rightmost roots come from the spectral (Chebyshev collocation) discretisation
of the infinitesimal generator (Breda, Maset & Vermiglio, SIAM J. Sci. Comput. 27 (2005)),
polished by Newton's method on chi.  Every function takes the
:class:`~derive.numeric.rhs.ModelFunctions` of a model description
(:func:`derive.numeric.rhs.model_functions`); for a neutral model the generator's domain
condition holds the derivative of the interpolant at -n tau.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from derive.numeric.rhs import (
    KIND_ORDER,
    PAPER_LAYOUT,
    Input,
    ModelFunctions,
    linear_coefficients,
)


class NoHopfError(RuntimeError):
    """No Hopf crossing was found in the scanned delay range (one-line message)."""


@dataclass(frozen=True)
class SpectralOptions:
    """Options of the spectral discretisation.

    Attributes:
        nodes: Chebyshev degree N (N + 1 nodes on [-2 tau, 0]); the matrix has size 2(N + 1).
        newton_tol: stop the Newton polishing when |chi| is below this (relative to scale).
        newton_maxiter: Newton iterations per root.
        real_part_floor: only roots with a real part above this (1/s) are returned.
        count: at most this many rightmost roots are returned.
    """

    nodes: int = 40
    newton_tol: float = 1e-14
    newton_maxiter: int = 30
    real_part_floor: float = -30.0
    count: int = 12


@dataclass(frozen=True)
class CharacteristicFunction:
    """chi(lambda; tau) of the linearised DDE with its exact partial derivatives.

    chi(lambda) = lambda^2 - sum_j c_j lambda^{p_j} e^{-n_j lambda tau}, one term per input
    (kind, n_j) of the layout (p = 0, 1, 2 for phi, phi', phi''); for the paper's layout

        chi = lambda^2 - c0 - c1 e^{-lambda tau} - (c2 + c3 lambda) e^{-2 lambda tau},

    equation (8) with c0 = a + b, c1 = -F k_f r_0, c2 = -P, c3 = -D.

    Attributes:
        tau: the base delay tau (s).
        c: coefficients of the inputs (layout order).
        dc_dtau: their derivatives with respect to tau.
        layout: the inputs (kind, n) (default: the paper's).
    """

    tau: float
    c: tuple[float, ...]
    dc_dtau: tuple[float, ...] = (0.0, 0.0, 0.0, 0.0)
    layout: tuple[Input, ...] = PAPER_LAYOUT

    def _terms(self) -> list[tuple[float, float, int, int]]:
        return [(c, d, KIND_ORDER[k], n)
                for c, d, (k, n) in zip(self.c, self.dc_dtau, self.layout, strict=True)]

    def value(self, lam: complex) -> complex:
        out = lam * lam
        for c, _, p, n in self._terms():
            out = out - c * lam**p * np.exp(-n * lam * self.tau)
        return out

    def d_lambda(self, lam: complex) -> complex:
        t = self.tau
        out = 2 * lam
        for c, _, p, n in self._terms():
            e = np.exp(-n * lam * t)
            out = out - c * ((p * lam ** (p - 1) if p else 0.0) - n * t * lam**p) * e
        return out

    def d_tau(self, lam: complex) -> complex:
        out = 0.0
        for c, d, p, n in self._terms():
            e = np.exp(-n * lam * self.tau)
            out = out + (c * n * lam - d) * lam**p * e
        return out

    @property
    def neutral(self) -> bool:
        return any(k == "w" for k, _ in self.layout)

    @property
    def max_delay(self) -> int:
        return max(n for _, n in self.layout)

    @property
    def neutral_coefficient(self) -> float:
        """Sum of the phi''(t - n tau) coefficients (one neutral delay: the A of [12] up to
        sign); the essential spectrum sits at Re lambda = ln|c| / (n tau)."""
        return float(sum(c for c, (k, _) in zip(self.c, self.layout, strict=True) if k == "w"))

    def delay_matrices(self) -> tuple[dict[int, np.ndarray], dict[int, np.ndarray]]:
        """({n: A_n}, {n: B_n}) of the first-order system y = (phi, phi'),
        y'(t) = sum_n A_n y(t - n tau) + sum_n B_n y'(t - n tau); A_0 includes phi' = psi."""
        a: dict[int, np.ndarray] = {0: np.array([[0.0, 1.0], [0.0, 0.0]])}
        b: dict[int, np.ndarray] = {}
        for c, _, p, n in self._terms():
            if p == 2:
                b.setdefault(n, np.zeros((2, 2)))[1, 1] += c
            else:
                a.setdefault(n, np.zeros((2, 2)))[1, p] += c
        return a, b

    def null_vector(self, lam: complex) -> np.ndarray:
        """Right null vector v of the characteristic matrix at a root, normalised v[0] = 1."""
        a, b = self.delay_matrices()
        m = lam * np.eye(2, dtype=complex)
        for n, an in a.items():
            m = m - an * np.exp(-n * lam * self.tau)
        for n, bn in b.items():
            m = m - lam * bn * np.exp(-n * lam * self.tau)
        _, _, vh = np.linalg.svd(m)
        v = vh.conj()[-1]
        return v / v[0]


def characteristic_function(model: ModelFunctions, tau: float,
                            equilibrium: float = 0.0) -> CharacteristicFunction:
    """The characteristic function of the linearisation at phi = 0 for delay tau ((8) for the
    paper's model).

    With ``equilibrium`` = phi* != 0 the same for the linearisation at that equilibrium.
    """
    c, dc = linear_coefficients(model, tau, equilibrium)
    return CharacteristicFunction(tau=float(tau), c=tuple(float(x) for x in c),
                                  dc_dtau=tuple(float(x) for x in dc), layout=model.layout)


def _cheb(n: int) -> tuple[np.ndarray, np.ndarray]:
    """Chebyshev extremal points x_j = cos(j pi / n) and the differentiation matrix."""
    x = np.cos(np.pi * np.arange(n + 1) / n)
    c = np.ones(n + 1)
    c[0] = c[-1] = 2.0
    c *= (-1.0) ** np.arange(n + 1)
    dx = x[:, None] - x[None, :]
    d = np.outer(c, 1.0 / c) / (dx + np.eye(n + 1))
    d -= np.diag(d.sum(axis=1))
    return x, d


def _barycentric_row(x: np.ndarray, xi: float) -> np.ndarray:
    """Lagrange weights l_j(xi) on Chebyshev extremal points x."""
    n = x.size - 1
    w = (-1.0) ** np.arange(n + 1)
    w[0] *= 0.5
    w[-1] *= 0.5
    diff = xi - x
    hit = np.isclose(diff, 0.0, atol=1e-15)
    if hit.any():
        row = np.zeros(n + 1)
        row[np.argmax(hit)] = 1.0
        return row
    t = w / diff
    return t / t.sum()


def generator_matrix(chi: CharacteristicFunction, nodes: int) -> np.ndarray:
    """Spectral discretisation of the infinitesimal generator on [-N tau, 0] (size 2(N+1)),
    N the largest delay multiple.

    Node j carries u(theta_j), theta_j = N tau (x_j - 1)/2, x_j = cos(j pi/N); rows j >= 1 are
    u'(theta_j) (Chebyshev differentiation), row 0 is the DDE (the domain condition).  In the
    neutral case the condition holds u'(-n tau), the derivative of the interpolant there.
    """
    x, d = _cheb(nodes)
    big_n = chi.max_delay
    d = d * (2.0 / (big_n * chi.tau))
    a, b = chi.delay_matrices()
    m = np.kron(d, np.eye(2))
    row0 = np.zeros((2, 2 * (nodes + 1)))
    for n, an in a.items():
        row0 += np.kron(_barycentric_row(x, 1.0 - 2.0 * n / big_n)[None, :], an)
    for n, bn in b.items():
        row0 += np.kron((_barycentric_row(x, 1.0 - 2.0 * n / big_n) @ d)[None, :], bn)
    m[0:2, :] = row0
    return m


def polish_root(chi: CharacteristicFunction, lam0: complex, tol: float = 1e-14,
                maxiter: int = 30) -> tuple[complex, bool]:
    """Newton's method on chi from lam0; returns (root, converged)."""
    lam = complex(lam0)
    for _ in range(maxiter):
        f = chi.value(lam)
        df = chi.d_lambda(lam)
        if df == 0:
            return lam, False
        step = f / df
        lam -= step
        if abs(step) <= tol * max(1.0, abs(lam)):
            return lam, True
    return lam, abs(chi.value(lam)) <= 1e3 * tol * max(1.0, abs(lam) ** 2)


def rightmost_roots(model: ModelFunctions, tau: float,
                    options: SpectralOptions = SpectralOptions(),
                    chi: CharacteristicFunction | None = None) -> np.ndarray:
    """Rightmost characteristic roots at delay tau, spectral estimate + Newton on chi ((8)).

    Returns distinct polished roots with Re > ``real_part_floor``, sorted by decreasing real
    part; each complex pair appears as both members.
    """
    if chi is None:
        chi = characteristic_function(model, tau)
    eig = np.linalg.eigvals(generator_matrix(chi, options.nodes))
    eig = eig[eig.real > options.real_part_floor]
    eig = eig[np.argsort(-eig.real)][: 2 * options.count + 2]
    roots: list[complex] = []
    for lam0 in eig:
        lam, ok = polish_root(chi, lam0, options.newton_tol, options.newton_maxiter)
        if not ok or abs(lam - lam0) > 0.1 * (1.0 + abs(lam0)):
            lam = complex(lam0)  # keep the spectral value if Newton wandered off
        if abs(lam.imag) < 1e-12 * max(1.0, abs(lam)):
            lam = complex(lam.real, 0.0)
        if all(abs(lam - r) > 1e-8 * max(1.0, abs(lam)) for r in roots):
            roots.append(lam)
    out = np.array(sorted(roots, key=lambda z: (-z.real, -z.imag)))
    return out[: options.count]


def unstable_root_count(model: ModelFunctions, tau: float,
                        options: SpectralOptions = SpectralOptions()) -> int:
    """Number of characteristic roots with positive real part (with multiplicity 1 each)."""
    roots = rightmost_roots(model, tau, options)
    return int(np.count_nonzero(roots.real > 0))


def unstable_root_counts(model: ModelFunctions, taus: np.ndarray,
                         options: SpectralOptions = SpectralOptions()) -> np.ndarray:
    """:func:`unstable_root_count` on a grid of delays (for stability charts)."""
    return np.array([unstable_root_count(model, float(t), options)
                     for t in np.asarray(taus, dtype=float).ravel()], dtype=int)


@dataclass(frozen=True)
class HopfPoint:
    """A pair of roots +-i omega_c on the imaginary axis at tau = tau_c.

    Attributes:
        tau_c: critical delay (s).
        omega_c: critical angular frequency (rad/s).
        residual: |chi(i omega_c; tau_c)| after Newton.
        crossing_speed: Re d lambda / d tau at the crossing (1/s^2), sign = direction (19).
        eigenvector: null vector (1, i omega) of the characteristic matrix for (phi, phi').
        iterations: Newton iterations used.
    """

    tau_c: float
    omega_c: float
    residual: float
    crossing_speed: float
    eigenvector: tuple[complex, complex]
    iterations: int

    @property
    def period(self) -> float:
        return 2.0 * np.pi / self.omega_c


@dataclass(frozen=True)
class HopfOptions:
    """Options of the Hopf-point search.

    Attributes:
        tau_min, tau_max: scanned delay range (s).
        scan_points: number of delays in the scan for the first sign change of max Re lambda.
        spectral_nodes: Chebyshev degree of the scan (the scan is only a starting guess).
        tol: Newton stops when the step in (omega, tau) is below tol (relative).
        maxiter: Newton iterations.
    """

    tau_min: float = 0.005
    tau_max: float = 0.6
    scan_points: int = 24
    spectral_nodes: int = 20
    tol: float = 1e-15
    maxiter: int = 40


def newton_hopf(model: ModelFunctions, omega0: float, tau0: float, tol: float = 1e-15,
                maxiter: int = 40) -> HopfPoint:
    """Newton's method on chi(i omega; tau) = 0 (real and imaginary parts) in (omega, tau)."""
    omega, tau = float(omega0), float(tau0)
    chi = characteristic_function(model, tau)
    it = 0
    for it in range(1, maxiter + 1):
        chi = characteristic_function(model, tau)
        lam = 1j * omega
        f = chi.value(lam)
        j_omega = 1j * chi.d_lambda(lam)
        j_tau = chi.d_tau(lam)
        jac = np.array([[j_omega.real, j_tau.real], [j_omega.imag, j_tau.imag]])
        step = np.linalg.solve(jac, [f.real, f.imag])
        omega -= step[0]
        tau -= step[1]
        if abs(step[0]) <= tol * abs(omega) and abs(step[1]) <= tol * abs(tau):
            break
        if it >= 4 and abs(step[0]) <= 4 * tol * abs(omega) and abs(step[1]) <= 4 * tol * abs(tau):
            break
    else:
        raise NoHopfError(f"Newton on (8) did not converge from omega={omega0}, tau={tau0}")
    chi = characteristic_function(model, tau)
    lam = 1j * omega
    speed = -chi.d_tau(lam) / chi.d_lambda(lam)
    v = chi.null_vector(lam)
    return HopfPoint(tau_c=tau, omega_c=abs(omega), residual=float(abs(chi.value(lam))),
                     crossing_speed=float(speed.real), eigenvector=(complex(v[0]), complex(v[1])),
                     iterations=it)


def _rightmost(model: ModelFunctions, tau: float, nodes: int) -> complex:
    roots = rightmost_roots(model, tau, SpectralOptions(nodes=nodes, count=2))
    return complex(roots[0]) if roots[0].imag >= 0 else complex(roots[0]).conjugate()


def hopf_point(model: ModelFunctions, options: HopfOptions = HopfOptions()) -> HopfPoint:
    """The first Hopf point along tau: scan for the first delay where the rightmost root pair
    crosses into Re lambda > 0, then Newton on (8) at lambda = i omega in (omega, tau).

    Raises :class:`NoHopfError` if the zero equilibrium is unstable already at ``tau_min``,
    the first crossing is a real root, or nothing crosses in the range.
    """
    taus = np.linspace(options.tau_min, options.tau_max, options.scan_points)
    prev_tau, prev = taus[0], _rightmost(model, taus[0], options.spectral_nodes)
    if prev.real > 0:
        raise NoHopfError(f"the upright equilibrium is already unstable at tau={prev_tau:g} s")
    for tau in taus[1:]:
        cur = _rightmost(model, tau, options.spectral_nodes)
        if cur.real > 0:
            frac = -prev.real / (cur.real - prev.real)
            tau0 = prev_tau + frac * (tau - prev_tau)
            omega0 = prev.imag + frac * (cur.imag - prev.imag)
            if omega0 <= 1e-9:
                raise NoHopfError(f"the first crossing near tau={tau0:g} s is a real root "
                                  "(static instability, no Hopf point)")
            return newton_hopf(model, omega0, tau0, options.tol, options.maxiter)
        prev_tau, prev = tau, cur
    raise NoHopfError(f"no root crosses the imaginary axis for tau in "
                      f"[{options.tau_min:g}, {options.tau_max:g}] s")


def stability_crossings(model: ModelFunctions, tau_min: float, tau_max: float,
                        scan_points: int = 200, nodes: int = 30) -> list[HopfPoint]:
    """All delays in [tau_min, tau_max] where a root pair crosses the imaginary axis.

    The unstable-root count is scanned; in each interval where it changes, the root pair
    nearest the imaginary axis is followed to the axis by :func:`newton_hopf`.
    """
    taus = np.linspace(tau_min, tau_max, scan_points)
    opts = SpectralOptions(nodes=nodes)
    counts = []
    root_sets = []
    for tau in taus:
        r = rightmost_roots(model, tau, opts)
        root_sets.append(r)
        counts.append(int(np.count_nonzero(r.real > 0)))
    out: list[HopfPoint] = []
    for k in range(len(taus) - 1):
        if counts[k] == counts[k + 1]:
            continue
        mid = 0.5 * (taus[k] + taus[k + 1])
        r = rightmost_roots(model, mid, opts)
        r = r[r.imag > 1e-9]
        if r.size == 0:
            continue
        lam = r[np.argmin(np.abs(r.real))]
        out.append(newton_hopf(model, lam.imag, mid))
    return out
