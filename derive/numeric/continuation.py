"""Pseudo-arclength continuation in tau of the periodic orbits born at the Hopf point.

The branch starts at the Hopf point (tau_c, omega_c) of :func:`derive.numeric.linear.hopf_point`
with the critical eigenvector as the initial tangent, and is followed until tau passes
``tau_max``, the period passes ``period_max`` (the orbit approaches the saddle equilibria
phi* != 0 created by the torque saturation and the period diverges: the delay at which small
sway becomes a fall), or Newton fails at the minimum step.  ``model`` is the
:class:`~derive.numeric.rhs.ModelFunctions` of any model description
(:func:`derive.numeric.rhs.model_functions`).
"""

from __future__ import annotations

import dataclasses
import functools
import itertools
import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from derive.numeric.collocation import (
    CollocationOptions,
    CollocationSystem,
    FloquetSummary,
    Mesh,
    Orbit,
    adapted_mesh,
    floquet_multipliers,
    remesh_vector,
    remesh_vectors,
    summarise_multipliers,
)
from derive.numeric.linear import (
    HopfOptions,
    HopfPoint,
    SpectralOptions,
    characteristic_function,
    hopf_point,
    rightmost_roots,
)
from derive.numeric.rhs import ModelFunctions, saddle_equilibria
from derive.numeric.sparse_lu import CSCMatrix, OrderedLU

#: the size of the collocation residual (max norm) that counts as rounding level
RESIDUAL_FLOOR = 1e-12


class NoConvergence(RuntimeError):
    """Newton's method did not converge on the collocation system."""


@dataclass(frozen=True)
class ContinuationOptions:
    """Options of the branch continuation.

    Attributes:
        collocation: mesh intervals and degree.
        tau_max: stop when tau exceeds this (s); None: no bound.
        period_max: stop when the period exceeds this (s) -- the period blow-up.
        amplitude_max: stop when the amplitude max |phi| exceeds this (rad); None: no bound.
            Where the saturation creates no saddle equilibria the period does not diverge and
            the orbits grow without bound: this is the end of such a branch.
        max_points: at most this many points (including the Hopf point).
        initial_step: first pseudo-arclength step (weighted norm, see ``period_weight``).
        min_step, max_step: step-size bounds.
        growth_max: the largest step multiplier from one point to the next.
        max_angle: target turn (rad) of the unit tangent per step: the step is scaled by
            max_angle / turn (curvature control), and a step that turns it by more than
            2.5 max_angle is retried shorter.
        easy_contraction, slow_iterations: a chord corrector whose steps shrank by less than
            a factor 1/easy_contraction per iteration does not lengthen the step; one with
            slow_iterations or more, a contraction above 0.3, or one that had to refactorise
            the Jacobian, shortens it (to 0.6).
        period_weight: weight (1/s) of the period in the arclength norm; the profile is
            measured by its rms value (phi in rad, phi'/omega_c in rad) and tau in s.
        newton_tol: Newton stops when the weighted error left (the step, or what the chord's
            contraction leaves after it) is below this.
        newton_maxiter: Newton iterations per correction.
        fold_iterations, fold_tol: a fold of cycles (dtau/ds changing sign) is located by at
            most fold_iterations regula-falsi corrections, until |dtau/ds| <= fold_tol.
        floquet: compute Floquet multipliers of every point.
        floquet_trust: multipliers count as resolved while |trivial multiplier - 1| is below
            this and, on the adapted (long-period) part at the two points of a fold of cycles
            or of a change of stability, a mesh with twice the intervals gives the same
            stability and max |mu| to within 10 floquet_trust (the check is run only there:
            elsewhere no result depends on it).
        adapt_every: re-distribute the mesh (same N, m) after every this many points, as
            DDE-BIFTOOL does; 0 keeps the uniform mesh.
        adapt_above: adapt only once the period exceeds this multiple of the Hopf period
            (near the Hopf point the orbit is nearly harmonic and the uniform mesh is best).
        adapt_change: move to the adapted mesh (the orbit re-solved on it at the same tau)
            only when some interval width changes by more than this (relative, as
            |log(h_new / h_old)|).
    """

    collocation: CollocationOptions = CollocationOptions()
    tau_max: float | None = None
    period_max: float = 30.0
    amplitude_max: float | None = None
    max_points: int = 400
    initial_step: float = 2e-4
    min_step: float = 1e-7
    max_step: float = 0.2
    growth_max: float = 2.0
    max_angle: float = 0.05
    easy_contraction: float = 0.05
    slow_iterations: int = 7
    period_weight: float = 1e-3
    newton_tol: float = 1e-11
    newton_maxiter: int = 10
    fold_iterations: int = 12
    fold_tol: float = 1e-10
    floquet: bool = True
    floquet_trust: float = 1e-2
    adapt_every: int = 1
    adapt_above: float = 3.0
    adapt_change: float = 0.1


@dataclass(frozen=True)
class BranchPoint:
    """One periodic orbit of the branch.

    Attributes:
        tau: delay tau (s).
        amplitude: max |phi| over the orbit (rad).
        period: period (s).
        floquet_max: largest modulus of the non-trivial Floquet multipliers (NaN if skipped).
        stable: floquet_max < 1.
        trivial_error: |trivial multiplier - 1|.
        newton_iterations: iterations of the correction.
        orbit: the discrete solution.
        floquet_reliable: trivial_error <= ContinuationOptions.floquet_trust (and, beside a
            fold or a change of stability on the adapted part, confirmed on the mesh with
            twice the intervals); near the heteroclinic end (long periods) a fixed mesh no
            longer resolves the multipliers.
        multipliers: the leading Floquet multipliers (largest modulus first).
    """

    tau: float
    amplitude: float
    period: float
    floquet_max: float
    stable: bool
    trivial_error: float
    newton_iterations: int
    orbit: Orbit = field(repr=False)
    floquet_reliable: bool = True
    multipliers: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=complex),
                                    repr=False, compare=False)

    @functools.cached_property
    def crossings(self) -> dict[str, tuple[int, complex | None]]:
        """Per kind of crossing (period doubling, torus, branch point): how many non-trivial
        multipliers of the kind lie outside the unit circle, and the one closest to it."""
        return _crossings(self)

    @property
    def critical_multiplier(self) -> complex | None:
        """The non-trivial Floquet multiplier closest to +1 (the trivial one, closest of all
        to 1, left out); None without multipliers."""
        mult = self.multipliers
        if mult.size < 2:
            return None
        rest = np.delete(mult, int(np.argmin(np.abs(mult - 1.0))))
        return complex(rest[int(np.argmin(np.abs(rest - 1.0)))])

    def as_dict(self) -> dict[str, float | bool]:
        return {"tau": self.tau, "amplitude": self.amplitude, "period": self.period,
                "floquet_max": self.floquet_max, "stable": self.stable,
                "trivial_multiplier_error": self.trivial_error,
                "floquet_reliable": self.floquet_reliable}


@dataclass(frozen=True)
class BranchEnd:
    """Why the continuation stopped.

    Attributes:
        reason: "tau_max reached", "period diverging", "amplitude bound", "no convergence"
            or "max_points".
        tau: tau of the last point (s).
        period: period of the last point (s).
        tau_blowup: for "period diverging", tau (s) where the period passes ``period_max``
            (linear interpolation between the last two points), else None.
        saddles: the non-zero equilibria phi* (rad) the orbit approaches.
        detail: a human-readable sentence.
        saddle_roots: the two rightmost characteristic roots (1/s) of the linearisation at
            phi* for the last tau: one unstable real root and the leading stable one.  Their
            sum (the saddle quantity) < 0 means the long-period orbits stay attracting.
        amplitude: max |phi| of the last point (rad).
        tau_amplitude: for "amplitude bound", tau (s) where the amplitude passes
            ``amplitude_max`` (linear interpolation between the last two points), else None.
    """

    reason: str
    tau: float
    period: float
    tau_blowup: float | None
    saddles: tuple[float, ...]
    detail: str
    saddle_roots: tuple[complex, ...] = ()
    amplitude: float = math.nan
    tau_amplitude: float | None = None

    @property
    def fall(self) -> bool:
        """The branch ends at the saddle equilibria (its period diverges): beyond this delay
        sway becomes a fall."""
        return self.reason == "period diverging" and bool(self.saddles)

    def as_dict(self) -> dict[str, object]:
        return {"reason": self.reason, "tau": self.tau, "period": self.period,
                "amplitude": self.amplitude, "tau_blowup": self.tau_blowup,
                "tau_amplitude": self.tau_amplitude, "fall": self.fall,
                "saddle_equilibria": list(self.saddles),
                "saddle_roots": [[z.real, z.imag] for z in self.saddle_roots],
                "detail": self.detail}


def _real_or_none(z: complex | None) -> float | None:
    return None if z is None else float(z.real)


@dataclass(frozen=True)
class Fold:
    """A fold of cycles: a turning point of the branch in tau (dtau/ds = 0), where a real
    Floquet multiplier passes through +1 (stability changes).

    Attributes:
        tau, amplitude, period: the fold orbit (s, rad, s).
        index: its position in ``Branch.points``.
        multiplier_before, multiplier_at, multiplier_after: the non-trivial multiplier
            closest to +1 (:attr:`BranchPoint.critical_multiplier`) at the branch point before
            the fold, at the fold and at the point after it.
    """

    tau: float
    amplitude: float
    period: float
    index: int
    multiplier_before: complex | None
    multiplier_at: complex | None
    multiplier_after: complex | None = None

    @staticmethod
    def of(before: BranchPoint, at: BranchPoint, index: int) -> Fold:
        return Fold(at.tau, at.amplitude, at.period, index, before.critical_multiplier,
                    at.critical_multiplier)

    def completed(self, after: BranchPoint) -> Fold:
        return dataclasses.replace(self, multiplier_after=after.critical_multiplier)

    @property
    def multiplier_crosses_one(self) -> bool:
        """The critical multiplier is real on both sides and on opposite sides of +1."""
        b, a = self.multiplier_before, self.multiplier_after
        return (b is not None and a is not None and abs(b.imag) == 0 == abs(a.imag)
                and (b.real - 1) * (a.real - 1) < 0)

    def as_dict(self) -> dict[str, object]:
        return {"tau": self.tau, "amplitude": self.amplitude, "period": self.period,
                "index": self.index,
                "multiplier_before": _real_or_none(self.multiplier_before),
                "multiplier_at": _real_or_none(self.multiplier_at),
                "multiplier_after": _real_or_none(self.multiplier_after),
                "multiplier_crosses_one": self.multiplier_crosses_one}


#: a complex multiplier counts for a torus bifurcation only if its argument is at least this
#: (rad) at both points: a pair that has just split off a double real multiplier near +1 (as
#: on the long branches of large alpha) is no Neimark-Sacker pair
TORUS_MIN_ARGUMENT = 1e-2


def _complex_json(z: complex | None) -> list[float] | None:
    return None if z is None else [float(z.real), float(z.imag)]


@dataclass(frozen=True)
class StabilityChange:
    """A Floquet multiplier crossing the unit circle other than at a fold of cycles
    (:class:`Fold`): ``kind`` "period doubling" (a real multiplier through -1), "torus" (a
    complex pair through |mu| = 1, Neimark-Sacker) or "branch point" (a real multiplier
    through +1 where tau does not turn: in these odd (Z2-symmetric) models the
    symmetry-breaking pitchfork of the symmetric orbits, where a branch of asymmetric orbits
    crosses; the branch followed goes on, with changed stability).

    Found between two consecutive branch points whose multipliers are resolved
    (``floquet_reliable``); tau, amplitude and period are interpolated linearly in |mu| - 1
    between them (not refined by Newton: the error is of the order of the step squared).

    Attributes:
        kind: "period doubling", "torus" or "branch point".
        tau, amplitude, period: the interpolated crossing (s, rad, s).
        index: the position in ``Branch.points`` of the point after the crossing.
        multiplier_before, multiplier_after: the crossing multiplier at the two points.
        destabilising: |mu| grows through 1 along the branch.
    """

    kind: str
    tau: float
    amplitude: float
    period: float
    index: int
    multiplier_before: complex
    multiplier_after: complex

    @property
    def destabilising(self) -> bool:
        return abs(self.multiplier_after) > 1 > abs(self.multiplier_before)

    def as_dict(self) -> dict[str, object]:
        return {"kind": self.kind, "tau": self.tau, "amplitude": self.amplitude,
                "period": self.period, "index": self.index,
                "multiplier_before": _complex_json(self.multiplier_before),
                "multiplier_after": _complex_json(self.multiplier_after),
                "destabilising": self.destabilising}


def _nontrivial(p: BranchPoint) -> np.ndarray:
    mult = p.multipliers
    if mult.size < 2:
        return np.zeros(0, dtype=complex)
    return np.delete(mult, int(np.argmin(np.abs(mult - 1.0))))


#: the multipliers of each kind of crossing: real negative (period doubling), non-real with
#: an argument of at least TORUS_MIN_ARGUMENT, one of each conjugate pair (torus), real
#: positive (branch point)
_CLASSES: dict[str, Callable[[np.ndarray], np.ndarray]] = {
    "period doubling": lambda m: m[(m.imag == 0) & (m.real < 0)],
    "torus": lambda m: m[(m.imag > 0) & (np.abs(np.angle(m)) >= TORUS_MIN_ARGUMENT)],
    "branch point": lambda m: m[(m.imag == 0) & (m.real > 0)],
}


def _outside(p: BranchPoint, kind: str) -> tuple[int, complex | None]:
    """How many multipliers of the kind lie outside the unit circle, and the one of them
    closest to the circle (None if the kind has none); computed once per point
    (:attr:`BranchPoint.crossings`)."""
    return p.crossings[kind]


def _crossings(p: BranchPoint) -> dict[str, tuple[int, complex | None]]:
    """:func:`_outside` for every kind of crossing."""
    rest = _nontrivial(p)
    out: dict[str, tuple[int, complex | None]] = {}
    for kind, select in _CLASSES.items():
        m = select(rest)
        if m.size == 0:
            out[kind] = (0, None)
        else:
            out[kind] = (int(np.count_nonzero(np.abs(m) > 1)),
                         complex(m[int(np.argmin(np.abs(np.abs(m) - 1)))]))
    return out


def _turns(points: tuple[BranchPoint, ...] | list[BranchPoint], i: int) -> bool:
    """Does tau turn at point i - 1 or point i (the steps before and after change sign)?"""
    steps = [points[k].tau - points[k - 1].tau
             for k in range(max(1, i - 1), min(len(points), i + 2))]
    return any(x * y <= 0 for x, y in itertools.pairwise(steps))


def stability_changes(points: tuple[BranchPoint, ...] | list[BranchPoint],
                      folds: tuple[Fold, ...] | list[Fold] = ()
                      ) -> tuple[StabilityChange, ...]:
    """Period doublings, torus bifurcations and branch points between consecutive points
    with resolved multipliers: the number of multipliers of the kind outside the unit circle
    changes (the Hopf point, index 0, left out; a real positive multiplier counts as a branch
    point only away from the folds and where tau does not turn).  The crossing is
    interpolated between the multipliers of the kind closest to the circle at both points."""
    at_fold = {f.index for f in folds}
    out: list[StabilityChange] = []
    for i in range(2, len(points)):
        b, a = points[i - 1], points[i]
        if not (b.floquet_reliable and a.floquet_reliable):
            continue
        for kind in _CLASSES:
            if kind == "branch point" and ({i - 1, i} & at_fold or _turns(points, i)):
                continue
            (nb, mb), (na, ma) = _outside(b, kind), _outside(a, kind)
            if mb is None or ma is None or nb == na or (abs(mb) - 1) * (abs(ma) - 1) >= 0:
                continue
            frac = (1 - abs(mb)) / (abs(ma) - abs(mb))
            out.append(StabilityChange(
                kind, b.tau + frac * (a.tau - b.tau),
                b.amplitude + frac * (a.amplitude - b.amplitude),
                b.period + frac * (a.period - b.period), i, mb, ma))
    return tuple(out)


@dataclass(frozen=True)
class Branch:
    """The Hopf point, the branch of periodic orbits, its folds of cycles, its other changes
    of stability (period doubling, torus) and why it ended."""

    hopf: HopfPoint
    points: tuple[BranchPoint, ...]
    end: BranchEnd
    folds: tuple[Fold, ...] = ()
    changes: tuple[StabilityChange, ...] = ()

    def as_dict(self) -> dict[str, object]:
        return {"hopf": {"tau_c": self.hopf.tau_c, "omega_c": self.hopf.omega_c,
                         "residual": self.hopf.residual},
                "branch": [p.as_dict() for p in self.points],
                "folds": [f.as_dict() for f in self.folds],
                "stability_changes": [c.as_dict() for c in self.changes],
                "end": self.end.as_dict()}


def _weights(mesh: Mesh, omega: float, period_weight: float) -> np.ndarray:
    n = mesh.size
    return np.concatenate([np.full(n, 1.0 / n), np.full(n, 1.0 / (n * omega**2)),
                           [period_weight**2, 1.0]])


def _factor(system: CollocationSystem, mat: CSCMatrix) -> OrderedLU:
    """Sparse LU of a bordered Jacobian (SuperLU, minimum degree on A^T + A, threshold
    partial pivoting at 0.1); a singular matrix raises :class:`NoConvergence`.  The natural
    ordering of the system's solver order would save the ordering, but near the saddles
    (long periods, an ill-conditioned Jacobian) it let the corrector fail short of the period
    bound on two shipped descriptions (delays_1_3_3, delays_2_3_3), where minimum degree
    reaches it."""
    try:
        return OrderedLU(mat, system.solver_order, system.solver_inverse,
                         permc_spec="MMD_AT_PLUS_A")
    except RuntimeError as exc:  # SuperLU: "Factor is exactly singular"
        raise NoConvergence(f"singular Jacobian ({exc})") from None


def _back(lu: object, rhs: np.ndarray) -> np.ndarray:
    x = lu.solve(rhs)
    if not np.all(np.isfinite(x)):
        raise NoConvergence("singular Jacobian")
    return x


@dataclass
class Correction:
    """A converged corrector: the point, the work it took and the factorisation it used.

    Attributes:
        u: the corrected orbit vector.
        iterations: Newton (chord) iterations.
        factorisations: sparse LU factorisations (1 unless the chord contraction was poor).
        lu: the last factorisation (of the bordered Jacobian near u, with the extra rows of the
            correction), reused for the tangent.
        contraction: the largest ratio of successive step sizes (the chord's convergence
            rate; small means the predictor was close).
    """

    u: np.ndarray
    iterations: int
    factorisations: int
    lu: object
    contraction: float


def correct(system: CollocationSystem, guess: np.ndarray, phase: np.ndarray,
            extra_row: np.ndarray, extra_rhs: float, weights: np.ndarray,
            tol: float = 1e-11, maxiter: int = 10, chord: bool = True,
            refactor_above: float = 0.2) -> Correction:
    """Newton on [collocation; phase . u = 0; extra_row . u = extra_rhs].

    With ``chord`` the Jacobian is factorised at the guess and kept while the steps shrink by
    at least ``refactor_above`` per iteration (a good predictor gives a few cheap iterations:
    residual and back-substitution only); otherwise, and whenever the contraction is poorer,
    it is refactorised at the current iterate (Newton).  Stops when the weighted error left
    is below ``tol``: the step itself, or the error a contraction at rate theta <= 1/2 (the
    ratio of the last two steps with one factorisation) leaves after a step s, at most
    theta s / (1 - theta); or when the steps stagnate at rounding level; raises
    :class:`NoConvergence`.
    """
    u = guess.copy()
    sqrt_w = np.sqrt(weights)
    prev = math.inf
    worst = 0.0
    lu = None
    nfact = 0
    res = None
    for it in range(1, maxiter + 1):
        same_lu = lu is not None  # this step and the last one with the same factorisation
        if lu is None:
            res, mat, _ = system.linearisation(u, (phase, extra_row), solver_order=True)
            lu = _factor(system, mat)
            nfact += 1
        elif res is None:
            res = system.residual(u)
        full = np.concatenate([res, [phase @ u, extra_row @ u - extra_rhs]])
        step = _back(lu, full)
        u -= step
        res = None
        if u[-2] <= 0 or u[-1] <= 0:
            raise NoConvergence("period or delay became non-positive")
        size = float(np.linalg.norm(sqrt_w * step))
        if not math.isfinite(size):
            raise NoConvergence("non-finite Newton step")
        rate = size / prev
        if (size <= tol or (same_lu and rate <= 0.5 and size * rate <= tol * (1.0 - rate))
                or (it >= 3 and size <= 1e3 * tol
                    and (size > 0.3 * prev or np.abs(full).max() <= RESIDUAL_FLOOR))):
            # converged (the step, or the error the contraction leaves after it, below tol);
            # or at rounding level: the steps no longer shrink, or the equations hold to
            # rounding while an ill-conditioned Jacobian (long periods) still turns rounding
            # into steps of 1e-13 .. 1e-10
            return Correction(u, it, nfact, lu, worst)
        noise = size <= 1e3 * tol  # at the rounding level of an ill-conditioned orbit
        if math.isfinite(rate) and not noise:
            worst = max(worst, rate)
        if not chord or (rate > refactor_above and not noise):
            lu = None
        prev = size
    raise NoConvergence(f"no convergence in {maxiter} Newton iterations")


def newton_correct(system: CollocationSystem, guess: np.ndarray, phase_ref: np.ndarray,
                   extra_row: np.ndarray, extra_rhs: float, weights: np.ndarray,
                   tol: float = 1e-11, maxiter: int = 10) -> tuple[np.ndarray, int]:
    """Newton on [collocation; phase condition; extra_row . u = extra_rhs] (a Jacobian at
    every iterate).  Returns (u, iterations); raises :class:`NoConvergence`."""
    c = correct(system, guess, system.phase_row(phase_ref), extra_row, extra_rhs, weights,
                tol, maxiter, chord=False)
    return c.u, c.iterations


def tangent(system: CollocationSystem, u: np.ndarray, phase_ref: np.ndarray,
            previous: np.ndarray, weights: np.ndarray) -> np.ndarray:
    """Unit tangent (weighted norm) of the branch at u, oriented along ``previous``."""
    phase = system.phase_row(phase_ref)
    _, mat, _ = system.linearisation(u, (phase, weights * previous), solver_order=True)
    rhs = np.zeros(mat.shape[0])
    rhs[-1] = 1.0
    t = _back(_factor(system, mat), rhs)
    return t / math.sqrt(float(np.sum(weights * t * t)))


def _tangent_from(lu: object, size: int, weights: np.ndarray) -> np.ndarray:
    """The kernel direction of the collocation + phase rows of a factorised bordered matrix
    whose last row is the previous tangent's: J t = e_last, normalised (weighted)."""
    rhs = np.zeros(size)
    rhs[-1] = 1.0
    t = _back(lu, rhs)
    return t / math.sqrt(float(np.sum(weights * t * t)))


def hopf_start(mesh: Mesh, hopf: HopfPoint) -> tuple[np.ndarray, np.ndarray]:
    """The Hopf point as a (zero-amplitude) orbit vector and the eigenvector tangent direction.

    The critical eigenfunction is Re(v e^{2 pi i s}) with v = (1, i omega_c) for (phi, phi').
    """
    s = mesh.points[:-1]
    v0, v1 = hopf.eigenvector
    z = np.exp(2j * np.pi * s)
    n = mesh.size
    u0 = np.concatenate([np.zeros(2 * n), [hopf.period, hopf.tau_c]])
    t0 = np.concatenate([(v0 * z).real, (v1 * z).real, [0.0, 0.0]])
    return u0, t0


#: how many leading Floquet multipliers a branch point keeps
_KEEP_MULTIPLIERS = 8


class _Unconfirmed:
    """The points of a branch whose multipliers still wait for the cross-check on the mesh
    with twice the intervals (:func:`_floquet_confirmed`: on the adapted, long-period part).
    The check is run only where a result depends on it: at a candidate fold of cycles, at
    the two points of a candidate change of stability (:func:`stability_changes`) and at a
    point whose stability differs from the last resolved point before it; elsewhere (a point
    that agrees with that one) ``floquet_reliable`` rests on its trivial multiplier alone."""

    def __init__(self, model: ModelFunctions, trust: float) -> None:
        self.model = model
        self.trust = trust
        self.ids: set[int] = set()

    def add(self, point: BranchPoint) -> BranchPoint:
        if point.floquet_reliable:
            self.ids.add(id(point))
        return point

    def confirm(self, point: BranchPoint) -> BranchPoint:
        """The point, its ``floquet_reliable`` cleared if the finer mesh disagrees."""
        if id(point) not in self.ids:
            return point
        self.ids.discard(id(point))
        system = CollocationSystem(self.model, point.orbit.mesh)
        summ = FloquetSummary(point.trivial_error, point.floquet_max, point.stable)
        if _floquet_confirmed(system, point.orbit.vector(), summ, self.trust):
            return point
        return dataclasses.replace(point, floquet_reliable=False)

    def changes(self, points: list[BranchPoint], folds: list[Fold]
                ) -> tuple[StabilityChange, ...]:
        """:func:`stability_changes` with the points on both sides of each candidate change
        confirmed first (in ``points``; a check can only clear a flag, so no new candidate
        appears), and every waiting point confirmed whose stability (stable, and the number
        of multipliers of each kind outside the unit circle) differs from the last resolved
        point before it: a point is left unchecked only where it agrees with that one."""
        last = None
        for j, p in enumerate(points):
            if not p.floquet_reliable:
                continue
            sign = (p.stable, *(_outside(p, kind)[0] for kind in _CLASSES))
            if last is not None and sign != last:
                points[j] = p = self.confirm(p)
            if p.floquet_reliable:
                last = sign
        for c in stability_changes(points, folds):
            for j in (c.index - 1, c.index):
                points[j] = self.confirm(points[j])
        return stability_changes(points, folds)


def _point(system: CollocationSystem, u: np.ndarray, iterations: int,
           floquet: bool, trust: float = 1e-2, unconfirmed: _Unconfirmed | None = None
           ) -> BranchPoint:
    """A branch point with its Floquet multipliers; with ``unconfirmed``, the point waits
    there for the refined-mesh cross-check of its multipliers."""
    orbit = Orbit.from_vector(system.mesh, u)
    reliable = False
    mult = np.zeros(0, dtype=complex)
    try:
        if floquet:
            mult = floquet_multipliers(system, u)
        summ = summarise_multipliers(mult) if floquet else None
    except (ValueError, RuntimeError, np.linalg.LinAlgError):
        summ = None
    if summ is not None:
        fmax, stable, terr = summ.max_nontrivial, summ.stable, summ.trivial_error
        reliable = bool(terr <= trust)
    else:
        fmax, stable, terr = float("nan"), False, float("nan")
    point = BranchPoint(tau=orbit.tau, amplitude=orbit.amplitude, period=orbit.period,
                        floquet_max=fmax, stable=stable, trivial_error=terr,
                        newton_iterations=iterations, orbit=orbit, floquet_reliable=reliable,
                        multipliers=mult[:_KEEP_MULTIPLIERS])
    return unconfirmed.add(point) if unconfirmed is not None else point


def _floquet_confirmed(system: CollocationSystem, u: np.ndarray, summ: FloquetSummary,
                       trust: float) -> bool:
    """Re-solve on a mesh with twice the intervals; the multipliers must agree."""
    fine_system = system.refined
    try:
        v, _ = orbit_at_tau(fine_system, remesh_vector(system.mesh, fine_system.mesh, u),
                            float(u[-1]), tol=1e-11, chord=True)
        check = summarise_multipliers(floquet_multipliers(fine_system, v))
    except (NoConvergence, RuntimeError, ValueError, np.linalg.LinAlgError):
        return False
    if abs(v[-2] / u[-2] - 1) > 0.5:
        return False
    return bool(check.trivial_error <= trust and check.stable == summ.stable
                and abs(check.max_nontrivial - summ.max_nontrivial) <= 10 * trust)


def _step_factor(corr: Correction, angle: float, options: ContinuationOptions) -> float:
    """How much to lengthen (> 1) or shorten the next step: the predictor's error and the
    chord's convergence, and the turn of the tangent (curvature x step) against its target."""
    f = options.growth_max
    if angle > 0:
        f = min(f, options.max_angle / angle)
    if (corr.factorisations > 1 or corr.iterations >= options.slow_iterations
            or corr.contraction > 0.3):
        f = min(f, 0.6)
    elif corr.contraction > options.easy_contraction:
        f = min(f, 1.0)
    return max(f, 0.5)


def continue_branch(model: ModelFunctions,
                    options: ContinuationOptions = ContinuationOptions(),
                    hopf: HopfPoint | None = None,
                    progress: Callable[[BranchPoint], None] | None = None) -> Branch:
    """Follow the periodic orbits from the Hopf point in tau (pseudo-arclength).

    Predictor: the tangent, taken from the factorisation the previous corrector ended with
    (one back-substitution); corrector: chord Newton (:func:`correct`); step: lengthened or
    shortened after every point by the turn of the tangent and the corrector's convergence
    (:func:`_step_factor`), between ``min_step`` and ``max_step``.  A change of sign of
    dtau/ds is a fold of cycles: located on the branch (:func:`_locate_fold`), reported in
    ``Branch.folds`` with the Floquet multiplier passing +1, and passed.  Multipliers through
    -1 (period doubling) or a complex pair through the unit circle (torus) are reported in
    ``Branch.changes`` (:func:`stability_changes`).  The end: the period passing
    ``period_max`` (the saddle equilibria: a fall, ``BranchEnd.fall``), or, where there are
    no saddles, the amplitude passing ``amplitude_max``; else tau_max, max_points or a
    corrector that fails at the minimum step.
    """
    if hopf is None:
        hopf = hopf_point(model, HopfOptions())
    mesh = Mesh.uniform(options.collocation)
    system = CollocationSystem(model, mesh)
    w = _weights(mesh, hopf.omega_c, options.period_weight)
    u, t = hopf_start(mesh, hopf)
    t = t / math.sqrt(float(np.sum(w * t * t)))
    ref = t.copy()  # phase reference for the first step: the eigenfunction
    points = [_point(system, u, 0, options.floquet, options.floquet_trust)]
    folds: list[Fold] = []
    unconfirmed = _Unconfirmed(model, options.floquet_trust)

    def checked(period: float) -> _Unconfirmed | None:
        return unconfirmed if period > options.adapt_above * hopf.period else None

    if progress:
        progress(points[-1])
    h = options.initial_step
    reason, detail = "max_points", f"stopped after {options.max_points} points"
    while len(points) < options.max_points:
        pred = u + h * t
        phase = system.phase_row(ref)
        try:
            corr = correct(system, pred, phase, w * t, float((w * t) @ pred), w,
                           options.newton_tol, options.newton_maxiter)
            new, its = corr.u, corr.iterations
            # the corrector must stay near the predictor: no jump to another solution (the
            # zero solution solves the collocation equations for every period)
            jump = math.sqrt(float(np.sum(w * (new - pred) ** 2)))
            if jump > 5.0 * h or abs(new[-2] - u[-2]) > 0.5 * u[-2]:
                raise NoConvergence(f"corrector jumped by {jump:.3g} for a step {h:.3g}")
            t_new = _tangent_from(corr.lu, new.size, w)
            angle = math.acos(min(1.0, abs(float(np.sum(w * t * t_new)))))
            if (angle > 2.5 * options.max_angle or corr.factorisations > 1
                    or corr.contraction > options.easy_contraction):
                # the factorisation was made at the predictor: where the corrector found the
                # predictor far from the branch (a poor contraction, a refactorisation) its
                # kernel is no tangent, and a turn above the retry bound must be the exact
                # tangent's; take the exact one.  (Otherwise the kernel at the predictor is
                # the tangent to about the contraction: a few 1e-3 rad.)
                t_new = tangent(system, new, ref, t, w)
                angle = math.acos(min(1.0, abs(float(np.sum(w * t * t_new)))))
            if angle > 2.5 * options.max_angle and h > options.min_step:
                raise NoConvergence(f"tangent turned by {angle:.3g} rad in one step")
        except (NoConvergence, RuntimeError, ValueError):
            h *= 0.5
            if h < options.min_step:
                reason, detail = "no convergence", (f"Newton failed at the minimum step near "
                                                    f"tau={u[-1]:.9g} s, period={u[-2]:.6g} s")
                if u[-2] > options.adapt_above * hopf.period:
                    # near the homoclinic orbit tau hardly moves: step in the period instead
                    more, reason, detail = _period_steps(system, u, options, hopf, progress,
                                                         options.max_points - len(points),
                                                         unconfirmed)
                    points += more
                break
            continue
        if options.tau_max is not None and new[-1] >= options.tau_max:
            # land exactly on tau_max: correct at fixed tau from the secant between the points
            frac = (options.tau_max - u[-1]) / (new[-1] - u[-1])
            guess = u + frac * (new - u)
            try:
                new, its = orbit_at_tau(system, guess, options.tau_max, tol=options.newton_tol)
            except (NoConvergence, RuntimeError, ValueError):
                pass
            points.append(_point(system, new, its, options.floquet, options.floquet_trust,
                                 checked(new[-2])))
            if progress:
                progress(points[-1])
            reason, detail = "tau_max reached", f"tau reached tau_max={options.tau_max:g} s"
            break
        if float(np.sum(w * t * t_new)) < 0:
            t_new = -t_new
        turned = t[-1] * t_new[-1] < 0 and len(points) > 1
        before = points[-1]
        point = _point(system, new, its, options.floquet, options.floquet_trust,
                       checked(new[-2]))
        if turned and _fold_between(before, point, options.floquet):
            before, point = unconfirmed.confirm(before), unconfirmed.confirm(point)
            points[-1] = before
        if turned and _fold_between(before, point, options.floquet):
            fold = _locate_fold(system, u, t, new, w, options)
            if fold is not None:
                points.append(_point(system, fold, 0, options.floquet, options.floquet_trust))
                folds.append(Fold.of(before, points[-1], len(points) - 1).completed(point))
                if progress:
                    progress(points[-1])
                if len(points) >= options.max_points:
                    break  # (the fold took the last place)
        points.append(point)
        if progress:
            progress(points[-1])
        u, t = new, t_new
        if (options.adapt_every and len(points) % options.adapt_every == 0
                and u[-2] > options.adapt_above * hopf.period):
            o = point.orbit
            mesh = adapted_mesh(system.mesh, o.phi, o.psi, 2 * np.pi / o.period)
            if _mesh_change(system.mesh, mesh) > options.adapt_change:
                u, t = remesh_vectors(system.mesh, mesh, u, t)
                t /= math.sqrt(float(np.sum(w * t * t)))
                system = CollocationSystem(model, mesh)
        ref = u
        if u[-2] > options.period_max:
            reason = "period diverging"
            detail = (f"period passed {options.period_max:g} s: the orbit approaches the "
                      "saddle equilibria created by the torque saturation")
            break
        if options.amplitude_max is not None and point.amplitude > options.amplitude_max:
            reason = "amplitude bound"
            detail = f"amplitude passed amplitude_max={options.amplitude_max:g} rad"
            break
        h = min(max(h * _step_factor(corr, angle, options), options.min_step), options.max_step)
    last = points[-1]
    tau_blowup = None
    if reason == "period diverging" and len(points) >= 2:
        a, b = points[-2], points[-1]
        frac = (options.period_max - a.period) / (b.period - a.period)
        tau_blowup = a.tau + frac * (b.tau - a.tau)
    tau_amplitude = None
    if reason == "amplitude bound" and len(points) >= 2:
        a, b = points[-2], points[-1]
        frac = (options.amplitude_max - a.amplitude) / (b.amplitude - a.amplitude)
        tau_amplitude = a.tau + frac * (b.tau - a.tau)
    saddles = tuple(x for x in saddle_equilibria(model) if x > 0)
    saddle_roots: tuple[complex, ...] = ()
    if saddles:
        chi = characteristic_function(model, last.tau, equilibrium=saddles[0])
        roots = rightmost_roots(model, last.tau, SpectralOptions(count=4), chi=chi)
        saddle_roots = tuple(complex(z) for z in roots[:2])
    end = BranchEnd(reason=reason, tau=last.tau, period=last.period, tau_blowup=tau_blowup,
                    saddles=saddles, detail=detail, saddle_roots=saddle_roots,
                    amplitude=last.amplitude, tau_amplitude=tau_amplitude)
    changes = unconfirmed.changes(points, folds) if options.floquet else ()
    return Branch(hopf=hopf, points=tuple(points), end=end, folds=tuple(folds),
                  changes=changes)


def _fold_between(before: BranchPoint, after: BranchPoint, floquet: bool) -> bool:
    """A turning point in tau between two points is a fold of cycles when a real Floquet
    multiplier passes +1 between them (both resolved); without Floquet multipliers every
    turning point counts.  (Near the period blow-up a fixed mesh lets tau jitter by ~1e-7
    with unresolved multipliers: no fold.)"""
    if not floquet:
        return True
    if not (before.floquet_reliable and after.floquet_reliable):
        return False
    b, a = before.critical_multiplier, after.critical_multiplier
    return (b is not None and a is not None and b.imag == 0 == a.imag
            and (b.real - 1) * (a.real - 1) < 0)


def _locate_fold(system: CollocationSystem, a: np.ndarray, ta: np.ndarray, b: np.ndarray,
                 w: np.ndarray, options: ContinuationOptions) -> np.ndarray | None:
    """The orbit between a and b where dtau/ds = 0 (a fold of cycles): the tau component of
    the unit tangent as a function of the arclength coordinate sigma along ta from a, zeroed by
    the Illinois variant of regula falsi; None if that fails.  tau is stationary there, so
    an error e in sigma moves tau by O(e^2) only."""
    phase = system.phase_row(a)
    row = w * ta

    def at(sigma: float) -> tuple[float, np.ndarray]:
        pred = a + sigma * ta
        c = correct(system, pred, phase, row, float(row @ pred), w, options.newton_tol,
                    options.newton_maxiter)
        tc = _tangent_from(c.lu, c.u.size, w)
        return float(tc[-1]), c.u

    lo, f_lo = 0.0, float(ta[-1])
    hi = float(row @ (b - a))
    try:
        f_hi, u_hi = at(hi)
    except (NoConvergence, RuntimeError, ValueError):
        return None
    best = u_hi
    side = 0
    for _ in range(options.fold_iterations):
        if f_hi == f_lo:
            break
        x = hi - f_hi * (hi - lo) / (f_hi - f_lo)
        try:
            f_x, u_x = at(x)
        except (NoConvergence, RuntimeError, ValueError):
            return None
        best = u_x
        if abs(f_x) <= options.fold_tol:
            break
        if (f_x > 0) == (f_hi > 0):
            hi, f_hi = x, f_x
            if side == -1:
                f_lo *= 0.5
            side = -1
        else:
            lo, f_lo = x, f_x
            if side == 1:
                f_hi *= 0.5
            side = 1
    return best
def _mesh_change(old: Mesh, new: Mesh) -> float:
    """The largest relative change of an interval width, max |log(h_new / h_old)|."""
    return float(np.max(np.abs(np.log(new.widths / old.widths))))


def _adapted(system: CollocationSystem, u: np.ndarray, tol: float, change: float = 0.0
             ) -> tuple[CollocationSystem, np.ndarray]:
    """The orbit u re-solved on a mesh adapted to it (same tau), or unchanged if that fails
    or if no interval width would change by more than ``change`` (:func:`_mesh_change`)."""
    o = Orbit.from_vector(system.mesh, u)
    mesh = adapted_mesh(system.mesh, o.phi, o.psi, 2 * np.pi / o.period)
    if _mesh_change(system.mesh, mesh) <= change:
        return system, u
    trial = CollocationSystem(system.model, mesh)
    try:
        moved, _ = orbit_at_tau(trial, remesh_vector(system.mesh, mesh, u), float(u[-1]), tol=tol,
                                chord=True)
    except (NoConvergence, RuntimeError, ValueError):
        return system, u
    same = (abs(Orbit.from_vector(mesh, moved).amplitude / o.amplitude - 1) < 0.1
            and abs(moved[-2] / o.period - 1) < 0.5)
    return (trial, moved) if same else (system, u)


def _period_steps(system: CollocationSystem, u: np.ndarray, options: ContinuationOptions,
                  hopf: HopfPoint, progress: Callable[[BranchPoint], None] | None,
                  budget: int, unconfirmed: _Unconfirmed | None = None
                  ) -> tuple[list[BranchPoint], str, str]:
    """Continue with the period as the parameter (tau free) once the arclength steps stall
    near the homoclinic orbit, where tau is nearly constant and the period grows without
    bound; the mesh is re-adapted at every point.  Returns (points, end reason, detail)."""
    points: list[BranchPoint] = []
    row = np.zeros(u.size)
    row[-2] = 1.0
    q = 0.02
    while len(points) < budget:
        target = u[-2] * (1.0 + q)
        guess = u.copy()
        guess[-2] = target
        w = _weights(system.mesh, 2 * np.pi / target, options.period_weight)
        try:
            new, its = newton_correct(system, guess, u, row, target, w, options.newton_tol,
                                      options.newton_maxiter)
            if abs(new[-1] / u[-1] - 1) > 1e-2:
                raise NoConvergence("tau jumped")
        except (NoConvergence, RuntimeError, ValueError):
            q *= 0.5
            if q < 1e-4:
                return points, "no convergence", (
                    f"Newton failed at fixed period near tau={u[-1]:.9g} s, "
                    f"period={u[-2]:.6g} s")
            continue
        system, u = _adapted(system, new, options.newton_tol)
        points.append(_point(system, u, its, options.floquet, options.floquet_trust,
                             unconfirmed))
        if progress:
            progress(points[-1])
        if u[-2] > options.period_max:
            return points, "period diverging", (
                f"period passed {options.period_max:g} s: the orbit approaches the saddle "
                "equilibria created by the torque saturation (last part stepped in the period)")
        q = min(2 * q, 0.1) if its <= 3 else q
    return points, "max_points", f"stopped after {options.max_points} points"


def orbit_at_tau(system: CollocationSystem, guess: np.ndarray, tau: float,
                 tol: float = 1e-12, maxiter: int = 20, chord: bool = False
                 ) -> tuple[np.ndarray, int]:
    """Correct a guess to the periodic orbit at fixed tau (phase reference: the guess); with
    ``chord`` the Jacobian is refactorised only when the convergence is slow."""
    g = guess.copy()
    g[-1] = tau
    row = np.zeros(g.size)
    row[-1] = 1.0
    w = _weights(system.mesh, 2 * np.pi / guess[-2], 1e-3)
    c = correct(system, g, system.phase_row(guess), row, tau, w, tol, maxiter, chord=chord)
    return c.u, c.iterations


def orbit_at_amplitude(system: CollocationSystem, hopf: HopfPoint, amplitude: float,
                       tol: float = 1e-13, maxiter: int = 20) -> tuple[np.ndarray, int]:
    """The small orbit whose projection on the critical eigenfunction has size ``amplitude``.

    Well conditioned arbitrarily close to the Hopf point (tau is an unknown), unlike fixing
    tau; used to measure the amplitude law near tau_c.
    """
    u0, t0 = hopf_start(system.mesh, hopf)
    row = t0 / float(t0 @ t0)
    guess = u0 + amplitude * t0
    w = _weights(system.mesh, hopf.omega_c, 1e-3)
    return newton_correct(system, guess, guess, row, amplitude, w, tol, maxiter)


@dataclass(frozen=True)
class Resolution:
    """How much an orbit of the branch moves when the mesh intervals are halved.

    Attributes:
        tau, period: the orbit checked (s): the longest-period point of the branch still on
            the uniform mesh (below ``adapt_above`` Hopf periods), where the branch is a
            graph over tau.
        amplitude_change, period_change: |fine / coarse - 1| at the same tau.
        resolved: both changes at most ``tolerance``.
    """

    tau: float
    period: float
    amplitude_change: float
    period_change: float
    resolved: bool

    def as_dict(self) -> dict[str, object]:
        return {"tau": self.tau, "period": self.period,
                "amplitude_change": self.amplitude_change,
                "period_change": self.period_change, "resolved": self.resolved}


def resolution_check(model: ModelFunctions, branch: Branch,
                     options: ContinuationOptions = ContinuationOptions(),
                     tolerance: float = 1e-4) -> Resolution | None:
    """Re-solve one orbit of the branch on the mesh with every interval halved (at its tau)
    and compare; None when the branch has no orbit beyond the Hopf point.  A coarse mesh
    gives a branch that may look complete and end at the wrong delay: at 40 x 4 the check
    moves the amplitude by ~1e-7, at 10 x 4 by ~1e-2."""
    limit = options.adapt_above * branch.hopf.period
    candidates = [p for p in branch.points[1:] if p.period <= limit and p.amplitude > 0]
    if not candidates:
        return None
    p = max(candidates, key=lambda q: q.period)
    system = CollocationSystem(model, p.orbit.mesh)
    fine = system.refined
    try:
        v, _ = orbit_at_tau(fine, remesh_vector(system.mesh, fine.mesh, p.orbit.vector()),
                            p.tau, tol=options.newton_tol)
    except (NoConvergence, RuntimeError, ValueError):
        return Resolution(p.tau, p.period, math.inf, math.inf, False)
    o = Orbit.from_vector(fine.mesh, v)
    da = abs(o.amplitude / p.amplitude - 1)
    dp = abs(o.period / p.period - 1)
    return Resolution(p.tau, p.period, da, dp, bool(da <= tolerance and dp <= tolerance))
