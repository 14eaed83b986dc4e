"""The audit report: for every printed formula of the paper, does it agree with the derivation?

``build_report()`` runs the checks (the same functions the tests run: derive.comparison, the
two-route comparison, Table 2, the DDE-BIFTOOL Hopf point, the continuation, every shipped
model description) and returns the report as markdown.
It lists every check it made, including those that passed.  Deterministic: no dates, fixed
number formats.  Writing the file is the command line's job (``python -m derive audit``).
"""

from __future__ import annotations

import dataclasses
import functools
import importlib.resources
import itertools
import json
import math
import pathlib
import textwrap
from dataclasses import dataclass

import numpy as np
import sympy as sp

from derive import symbols as S
from derive.analysis import HopfAnalysis, analyze, random_hopf_points
from derive.paper import comparison as C
from derive.paper import printed as paper
from derive.paper.expressions import evaluate, nonlinear_coefficients
from derive.paper.linear import derived_parameters
from derive.parameters import POINT_M

#: the DDE-BIFTOOL reference of point M shipped with the audit (see reference/README.md)
REFERENCE = pathlib.Path(str(importlib.resources.files("derive.paper") / "reference"
                             / "ddebiftool_point_M.json"))


@dataclass(frozen=True)
class TwoRouteResult:
    points: int
    max_rel_gamma: float
    max_rel_delta: float


def two_route_agreement(n: int = 200, seed: int = 7) -> TwoRouteResult:
    """gamma, Delta by multiple scales vs the independent route at n random parameter points
    (each at its first crossing): the largest relative differences."""
    worst_g = worst_d = 0.0
    for p, x in random_hopf_points(n, seed):
        g = complex(evaluate("gamma", p, x.omega, x.tau))
        gd = complex(evaluate("gamma_direct", p, x.omega, x.tau))
        d = complex(evaluate("Delta", p, x.omega, x.tau))
        dd = complex(evaluate("Delta_direct", p, x.omega, x.tau))
        worst_g = max(worst_g, abs(g - gd) / abs(g))
        worst_d = max(worst_d, abs(d - dd) / abs(d))
    return TwoRouteResult(n, worst_g, worst_d)


def _point_m_substitution() -> dict[sp.Symbol, complex | float]:
    """Numbers for every symbol a printed formula may contain, at point M's Hopf point."""
    r = analyze(POINT_M)
    sub: dict[sp.Symbol, complex | float] = dict(POINT_M.subs())
    for sym, expr in derived_parameters().items():
        sub[sym] = float(expr.subs(sub))
    sub.update({S.tau_c: r.tau_c, S.omega_c: r.omega_c, S.tau: r.tau_c, S.omega: r.omega_c,
                S.lam: 1j * r.omega_c, S.k: 0, S.mu: 1e-3, S.mu_1: 1.0, S.epsilon: 1e-3,
                S.K_p: POINT_M.P * POINT_M.JA, S.K_d: POINT_M.D * POINT_M.JA,
                S.K_f: POINT_M.F * POINT_M.JA, paper.re_gamma: r.gamma.real,
                paper.re_delta: r.delta.real, paper.rho: 0.01, paper.varphi: 0.01, paper.n: 1})
    for sym, expr in nonlinear_coefficients().items():
        sub[sym] = float(expr.subs(sub))
    return sub


def _num(expr: sp.Expr, sub: dict) -> complex:
    return complex(sp.N(expr.subs(sub)))


def _fmt_c(z: complex) -> str:
    if abs(z.imag) <= 1e-14 * max(1.0, abs(z.real)):
        return f"{z.real:.10g}"
    return f"{z.real:.10g} {'+' if z.imag >= 0 else '-'} {abs(z.imag):.10g} i"


def _ddebiftool(path: pathlib.Path) -> list[str]:
    ref = json.loads(path.read_text())["hopf"]
    r = analyze(POINT_M)
    w = r.omega_c * r.tau_c
    l1 = r.delta.real / ((1 + w**2) * w)
    rows = [("tau_c (s)", r.tau_c, ref["tau_c"]), ("omega_c (rad/s)", r.omega_c, ref["omega_c"]),
            ("L1 = Re Delta / ((1 + Omega^2) Omega)", l1, ref["L1"])]
    out = ["| quantity | derived | DDE-BIFTOOL | relative difference |", "|---|---|---|---|"]
    out += [f"| {n} | {a:.10g} | {b:.10g} | {abs(a - b) / abs(b):.2e} |" for n, a, b in rows]
    return [*out, ""]


@functools.cache
def point_m_branch():  # noqa: ANN201 - (ModelFunctions, HopfPoint, Branch)
    """The numeric model of point M, its Hopf point and the default branch (40 x 4) to the
    period blow-up: computed once, shared by the report and the tests."""
    from derive.numeric.continuation import continue_branch
    from derive.numeric.linear import hopf_point
    from derive.numeric.rhs import model_functions

    model = model_functions("paper", POINT_M)
    hopf = hopf_point(model)
    return model, hopf, continue_branch(model, hopf=hopf)


def _continuation_section(reference: pathlib.Path) -> list[str]:
    """The full nonlinear model by collocation (derive.numeric) against (36) and DDE-BIFTOOL."""
    from derive.numeric import branch_measures
    from derive.numeric.continuation import ContinuationOptions

    r = analyze(POINT_M)
    model, hopf, branch = point_m_branch()
    orbits = branch_measures.small_orbits(model, hopf, 4 * r.gamma.real / -r.delta.real)
    lines = [
        "## Continuation of the full model (sin, tanh) against (36)",
        "",
        "Periodic orbits by Gauss–Legendre collocation (40 intervals × degree 4,",
        "`derive/numeric`), amplitude max |φ| against ρ of (36) with the derived γ, Δ:",
        "",
        "| τ − τ_c (s) | amplitude (rad) | (36) (rad) | ratio − 1 |",
        "|---|---|---|---|",
    ]
    for dt, amp in orbits:
        rho = 2 * math.sqrt(-r.gamma.real / r.delta.real * dt)
        lines.append(f"| {dt:.3e} | {amp:.6e} | {rho:.6e} | {amp / rho - 1:+.2e} |")
    lines += ["", f"Numeric Hopf point: τ_c = {hopf.tau_c:.12f} s, ω_c = {hopf.omega_c:.10f} "
              f"rad/s (derived: {r.tau_c:.12f} s, {r.omega_c:.10f} rad/s).", ""]
    ref = json.loads(reference.read_text())
    dev = branch_measures.reference_deviations(model, hopf, branch, ref)
    end = branch.end
    lines += [
        "### The branch against DDE-BIFTOOL (point M, period < 5 s)",
        "",
        f"{len(dev)} reference points compared at equal τ − τ_c from each tool's own Hopf point:",
        f"largest |period ratio − 1| = {np.max(np.abs(dev[:, 2])):.1e}; amplitude ratio − 1 from",
        f"{np.min(dev[:, 1]):+.1e} to {np.max(dev[:, 1]):+.1e} (ours is the maximum of the",
        "polynomial profile; DDE-BIFTOOL's is the largest mesh value, which lies below it by up",
        "to 1 − cos(π/160) ≈ 1.9e-4 on 160 points per period).",
        "",
        f"End of the branch: {end.reason}; {end.detail}. The period passes "
        f"{ContinuationOptions().period_max:g} s at τ ≈ {end.tau_blowup:.6f} s (its last digits "
        "depend on the step sequence); saddle equilibria "
        f"φ* = ±{end.saddles[0]:.10f} rad." if end.tau_blowup is not None else
        f"End of the branch: {end.reason}; {end.detail}.",
        "",
    ]
    return lines


@dataclass(frozen=True)
class ModelRow:
    """One shipped model description at point M: the symbolic analysis, the numeric Hopf
    point, the amplitude law against collocation and the end of the branch."""

    name: str
    delays: str  #: foot:position:velocity[:acceleration], multiples of tau
    neutral: bool
    accel: float  #: acceleration gain A (0 for retarded models)
    position_delay: int  #: n of the position feedback delay n tau
    frequency_degree: int
    analysis: HopfAnalysis
    numeric_tau_c: float
    law_dtau: float  #: tau - tau_c (s) of the orbit closest to tau_c
    law_error: float  #: collocation amplitude / (36) - 1 there
    saddle: float  #: the saddle equilibrium phi* > 0 (rad) of the saturated torque
    saddle_tau: float  #: tau (s) where the amplitude reaches SADDLE_LEVEL phi*
    last_amplitude: float  #: amplitude (rad) of the last orbit of the branch
    end_reason: str  #: why the continuation stopped (not tabulated: see _models_section)
    end_tau: float  #: tau (s) of the period blow-up, else of the last point
    end_period: float  #: period (s) of the last point

    @property
    def tau_c_difference(self) -> float:
        """|numeric tau_c / analytic tau_c - 1|."""
        return abs(self.numeric_tau_c / self.analysis.tau_c - 1)

    @property
    def route_difference(self) -> float:
        """|Delta (multiple scales) - Delta (independent route)| / |Delta|."""
        a = self.analysis
        return abs(a.delta - a.delta_direct) / abs(a.delta)


CHANNEL_ORDER = ("foot", "position", "velocity", "acceleration")
#: the branch "ends" (for the table) where max|phi| reaches this fraction of phi*: there the
#: period is ~10 s and tau agrees to ~1e-8 between right-hand-side sources, while how and
#: where beyond it the continuation stops changes with the last bits of the arithmetic
SADDLE_LEVEL = 0.99


def _tau_at_amplitude(branch, level: float) -> float:
    """tau (s) where the branch's amplitude first reaches ``level`` (linear in between)."""
    taus = np.array([p.tau for p in branch.points])
    amps = np.array([p.amplitude for p in branch.points])
    i = int(np.argmax(amps >= level))
    if amps[i] < level or i == 0:
        return math.nan
    return float(taus[i - 1] + (level - amps[i - 1]) / (amps[i] - amps[i - 1])
                 * (taus[i] - taus[i - 1]))


@functools.cache
def model_rows() -> tuple[ModelRow, ...]:
    """Every shipped description (:mod:`derive.models`) at point M, its default A."""
    from derive import models
    from derive.cache import model_quantities
    from derive.numeric import branch_measures
    from derive.numeric.continuation import ContinuationOptions, continue_branch
    from derive.numeric.linear import hopf_point
    from derive.numeric.rhs import model_functions

    rows = []
    for name in models.shipped_models():
        desc = models.load(name)
        accel = desc.default_values().get("A", 0.0)
        r = analyze(POINT_M, 2.0, model=desc, accel=accel)
        model = model_functions(desc, POINT_M, accel)
        hopf = hopf_point(model)
        orbits = branch_measures.small_orbits(model, hopf, 4 * r.gamma.real / -r.delta.real)
        dt, amp = orbits[-1]
        # Floquet multipliers skipped: stability is not in the table, and ~15 % faster
        branch = continue_branch(model, ContinuationOptions(floquet=False), hopf=hopf)
        end = branch.end
        rows.append(ModelRow(
            name=name,
            delays=":".join(str(desc.delay_of(s)) for s in CHANNEL_ORDER if desc.delay_of(s)),
            neutral=desc.neutral, accel=accel if desc.neutral else 0.0,
            position_delay=desc.delay_of("position") or 0,
            frequency_degree=int(model_quantities(desc)["frequency_degree"].expr),
            analysis=r, numeric_tau_c=hopf.tau_c, law_dtau=float(dt),
            law_error=float(amp / (r.amplitude_coefficient * math.sqrt(dt)) - 1),
            saddle=end.saddles[0],
            saddle_tau=_tau_at_amplitude(branch, SADDLE_LEVEL * end.saddles[0]),
            last_amplitude=branch.points[-1].amplitude,
            end_reason=end.reason,
            end_tau=end.tau_blowup if end.tau_blowup is not None else end.tau,
            end_period=end.period))
    return tuple(rows)


def _small(x: float, floor: float = 1e-12) -> str:
    """A relative difference: below ``floor`` (round-off) as a bucket, else two digits, so
    the report does not change with the last bits of a machine's arithmetic."""
    return f"< {floor:.0e}" if x < floor else f"{x:.1e}"


def _branch_end(row: ModelRow) -> str:
    at_saddle = abs(row.last_amplitude / row.saddle - 1) <= 1e-3
    return f"{row.saddle_tau:.4f}" + (" (→ φ*)" if at_saddle else " (**not at φ***)")


def _models_section(rows: tuple[ModelRow, ...]) -> list[str]:
    from derive.numeric.continuation import ContinuationOptions

    lines = [
        "## Model descriptions (other delay ratios, acceleration feedback)",
        "",
        "Every shipped description of `derive/models/` at point M (body of Table 1, P = 10,",
        "D = 3, F = 0.0083, α = 15 Nm; A its default), delays as multiples of the base delay",
        "τ. Symbolic route (`derive/models/derivation.py`): τ_c from the frequency polynomial",
        "(degree: that of its polynomial, the analogue of the octic (17)), γ, Δ by multiple",
        "scales, compared with the independent route for Δ. Numeric route (`derive/numeric`):",
        "the Hopf point from spectral roots and Newton on the characteristic function of the",
        "linearised full model, the collocation orbit nearest τ_c against (36), and the branch",
        "to its end.",
        "",
        "| model | delays foot:pos:vel[:acc] | neutral | degree | τ_c (s) | ω_c (rad/s) | f (Hz)"
        " | Re γ | Re Δ | type | Δ two routes | τ_c numeric | (36) ratio − 1 | branch end τ (s) |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for row in rows:
        r = row.analysis
        name = f"`{row.name}`" + (f" (A = {row.accel:g})" if row.neutral else "")
        lines.append(
            f"| {name} | {row.delays} | {'yes' if row.neutral else 'no'} | "
            f"{row.frequency_degree} | {r.tau_c:.6f} | {r.omega_c:.4f} | {r.freq_hz:.4f} | "
            f"{r.gamma.real:.4f} | {r.delta.real:.2f} | {r.criticality} | "
            f"{_small(row.route_difference)} | {_small(row.tau_c_difference)} | "
            f"{row.law_error:+.1e} | {_branch_end(row)} |")
    dts = sorted({f"{row.law_dtau:.0e}" for row in rows})
    saddles = ", ".join(sorted({f"{row.saddle:.6f}" for row in rows})) + " rad"
    if "," not in saddles:
        saddles += " (every model)"
    lines += [
        "",
        *textwrap.wrap(
            "Δ two routes: |Δ_ms − Δ_direct| / |Δ|; τ_c numeric: |τ_c numeric / τ_c − 1|; "
            "(36) ratio − 1: collocation amplitude / ρ of (36) − 1 at τ − τ_c ≈ "
            f"{', '.join(dts)} s; branch end: τ where the amplitude max|φ| of the branch reaches "
            f"{SADDLE_LEVEL:g} φ*, with φ* = {saddles} the saddle equilibria of the "
            "saturated torque; → φ*: the last orbit lies within "
            "1e-3 of φ*. Beyond that the period grows without bound while τ hardly moves; the "
            f"continuation stops when the period passes {ContinuationOptions().period_max:g} s "
            "or when Newton fails at a long period, and which of the two, and τ there in the "
            "fifth digit, change with the last bits of the arithmetic (e.g. the generated "
            "CasADi against the lambdified SymPy right-hand side), so they are not tabulated.",
            92),
        "",
        *_models_discussion(rows),
        "",
    ]
    return lines


def _verb(before: float, after: float) -> str:
    return "raises" if after > before else "lowers"


def _rel(a: float, b: float) -> str:
    return f"{(a / b - 1) * 100:+.1f} %"


def _models_discussion(rows: tuple[ModelRow, ...]) -> list[str]:
    """What the table shows about the foot-pressure delay ratio and acceleration feedback
    (the paper's discussion proposes both); every number and comparison word comes from the
    rows."""
    retarded = sorted((r for r in rows if not r.neutral),
                      key=lambda r: int(r.delays.split(":")[0]) / r.position_delay)
    pd_delay = [r.position_delay * r.analysis.tau_c for r in retarded]
    pairs = list(itertools.pairwise(pd_delay))
    trend = ("decreases" if all(b < a for a, b in pairs) else
             "increases" if all(b > a for a, b in pairs) else "changes non-monotonically")
    freqs = [r.analysis.freq_hz for r in retarded]
    kinds = " or ".join(sorted({str(r.analysis.criticality) for r in rows}))
    ratios = ", ".join(f"{r.delays.split(':')[0]}:{r.position_delay}" for r in retarded)
    text = (
        f"Foot-pressure delay ratio (the retarded models, foot : position delay {ratios}): the "
        "position and velocity feedback delay at the loss of stability, n_pos τ_c, is "
        + ", ".join(f"{p:.3f}" for p in pd_delay)
        + f" s; it {trend} as the foot-pressure delay approaches the position delay. The "
        f"frequency stays within {min(freqs):.3f}–{max(freqs):.3f} Hz, and all "
        f"{len(rows)} Hopf points are {kinds}."
    )
    base = {r.name: r for r in rows}
    neutral = [r for r in rows if r.neutral]
    if "paper" in base and neutral:
        pr, ar = base["paper"], neutral[0]
        p, q = pr.analysis, ar.analysis
        text += (
            f" Acceleration feedback A = {ar.accel:g} (`{ar.name}`, the paper's delays) "
            f"{_verb(p.tau_c, q.tau_c)} τ_c from {p.tau_c:.4f} to {q.tau_c:.4f} s "
            f"({_rel(q.tau_c, p.tau_c)}), {_verb(p.freq_hz, q.freq_hz)} f from "
            f"{p.freq_hz:.3f} to {q.freq_hz:.3f} Hz and {_verb(-p.delta.real, -q.delta.real)} "
            f"|Re Δ| from {-p.delta.real:.0f} to {-q.delta.real:.0f}; the coefficient of (36) "
            f"thus goes from {p.amplitude_coefficient:.3f} to {q.amplitude_coefficient:.3f} "
            f"rad/√s, and its branch reaches {SADDLE_LEVEL:g} φ* "
            f"{1e3 * (ar.saddle_tau - q.tau_c):.1f} ms above τ_c (paper: "
            f"{1e3 * (pr.saddle_tau - p.tau_c):.1f} ms)."
        )
    return textwrap.wrap(text, 92)


#: the issue's author (issue 13), to check against: tau_fall at point M, the saddles, and
#: DDE-BIFTOOL's fold of cycles at alpha = 2500 Nm
ISSUE_TAU_FALL_M = 0.124904
ISSUE_SADDLE_M = 0.0402648
DDEBIFTOOL_FOLD_2500 = 0.104429
#: the cells of the fall section: alpha at point M (Nm), and P (s^-2) along D = 3 s^-1
FALL_ALPHAS = (15.0, 60.0, 300.0, 1000.0, 2500.0, 5000.0)
FALL_PS = (6.0, 8.0, 10.0, 15.0, 20.0, 30.0, 40.0)
FALL_ALPHAS_51 = (15.0, 200.0, 400.0, 600.0, 1000.0)
FALL_PS_D7 = (5.0, 10.0 / 1.3, 10.0, 15.0)


def saddle_limit(params, lo: float = 1.0, hi: float = 1e4) -> float:  # noqa: ANN001
    """The torque limit alpha (Nm) below which the saturation creates saddle equilibria
    phi* != 0 (|phi*| <= 1.5 rad), by bisection on their existence (40 halvings)."""
    from derive.numeric.rhs import model_functions, saddle_equilibria

    for _ in range(40):
        mid = 0.5 * (lo + hi)
        if saddle_equilibria(model_functions("paper", params.replace(alpha=mid))):
            lo = mid
        else:
            hi = mid
    return lo


def bautin_split(params, alphas: tuple[float, float] = (15.0, 30.0)):  # noqa: ANN001, ANN201
    """(A, B, alpha_B): Re Delta = A + B / alpha^2 solved from the derived Re Delta at two
    torque limits (alpha enters only the cubic saturation terms, so this is exact up to
    rounding); alpha_B = sqrt(-B/A) where A B < 0, else None."""
    a1, a2 = alphas
    d1 = analyze(params.replace(alpha=a1)).delta.real
    d2 = analyze(params.replace(alpha=a2)).delta.real
    b = (d1 - d2) / (1 / a1**2 - 1 / a2**2)
    a = d1 - b / a1**2
    return a, b, (math.sqrt(-b / a) if a * b < 0 else None)


def _ms(x: float) -> str:
    return "—" if not math.isfinite(x) else f"{x * 1e3:.3f}"


def _s(x: float) -> str:
    return "—" if not math.isfinite(x) else f"{x:.6f}"


def _fall_section() -> list[str]:
    """When does sway turn into a fall: the criticality boundary, the atlas's cells along
    alpha and along P, and the (P, D) map (drawn by ``make figures``)."""
    from derive.atlas import REGIONS, AtlasSpec, Axis, Numerics, compute_cell
    from derive.models import load

    n = Numerics()
    lines = [
        "## When does sway turn into a fall",
        "",
        "α enters only the cubic saturation terms of Δ, so Re Δ = A + B/α² exactly: A from",
        "the gravity term sin φ, B from tanh. The Hopf point is subcritical above",
        "α_B = √(−B/A) (where A·B < 0). Here A and B are solved from the derived Re Δ at",
        "α = 15 and 30 Nm (two evaluations of the analysis), Re Δ is evaluated again at α_B,",
        "and α_B is compared with the closed form the derivation gives (`alpha_bautin`):",
        "",
        "| point | A | B (Nm²) | α_B (Nm) | Re Δ(α_B) / Re Δ(15 Nm) | closed form `alpha_bautin` |",
        "|---|---|---|---|---|---|",
    ]
    spec0 = AtlasSpec(model=load("paper"), params=POINT_M.as_dict(), accel=0.0, tau_max=1.0,
                      x=Axis("P", 10.0, 10.0, 1), y=Axis("D", 3.0, 3.0, 1))
    for label, params in (("M (P = 10, D = 3)", POINT_M),
                          ("P = 5, D = 1", POINT_M.replace(P=5.0, D=1.0))):
        a, b, ab = bautin_split(params)
        closed = analyze(params).alpha_bautin
        ratio = (analyze(params.replace(alpha=ab)).delta.real
                 / analyze(params.replace(alpha=15.0)).delta.real) if ab else math.nan
        lines.append(f"| {label} | {a:.6g} | {b:.6g} | {ab:.2f} | {_small(abs(ratio), 1e-12)} | "
                     + ("none" if closed is None else
                        f"{closed:.2f} (rel. diff. {_small(abs(closed / ab - 1), 1e-12)})")
                     + " |")
    lines += [
        "",
        "Per cell the atlas (`python -m derive atlas`, `derive/atlas.py`) continues the branch",
        f"of periodic orbits from the Hopf point ({n.intervals} intervals × degree {n.degree},",
        f"to a period of {n.period_max:g} s or an amplitude of {n.amplitude_max:.4g} rad where",
        "there are no saddles) and labels the cell:",
        "",
        *[f"* **{REGIONS[c][0]}** — {REGIONS[c][1]}" for c in sorted(REGIONS) if c >= 0],
    ]
    cells = {}
    for (p_gain, d_gain), alphas in (((10.0, 3.0), FALL_ALPHAS), ((5.0, 1.0), FALL_ALPHAS_51)):
        params = POINT_M.replace(P=p_gain, D=d_gain)
        lines += [
            "",
            f"### Along α at (P, D) = ({p_gain:g}, {d_gain:g})"
            + (" (point M)" if params == POINT_M else ""),
            "",
            f"Saddle equilibria φ* ≠ 0 exist for α below {saddle_limit(params):.2f} Nm "
            "(bisection on their existence).",
            "",
            "| α (Nm) | Re Δ | region | τ_c (s) | τ_fold (s) | τ_fall (s) | fall window (ms) |",
            "|---|---|---|---|---|---|---|",
        ]
        spec = AtlasSpec(model=load("paper"), params=params.as_dict(), accel=0.0,
                         tau_max=1.0, x=Axis("alpha", 15.0, 15.0, 1),
                         y=Axis("D", d_gain, d_gain, 1))
        for alpha in alphas:
            one = dataclasses.replace(spec, x=Axis("alpha", alpha, alpha, 1))
            cells[p_gain, alpha] = c = compute_cell(one, 0, 0)[2]
            lines.append(f"| {alpha:g} | {c['re_delta']:.4g} | {REGIONS[int(c['region'])][0]}"
                         f" | {_s(c['tau_c'])} | {_s(c['tau_fold'])} | {_s(c['tau_fall'])} | "
                         f"{_ms(c['fall_window'])} |")
    m, big = cells[10.0, 15.0], cells[10.0, 2500.0]
    _, _, branch = point_m_branch()
    lines += [
        "",
        f"At point M the period diverges at τ_fall = {m['tau_fall']:.7f} s in the atlas's cell",
        f"(to a period of {n.period_max:g} s; {branch.end.tau_blowup:.7f} s on 40 × 4 to a period"
        " of 30 s; the issue's author:",
        f"{ISSUE_TAU_FALL_M} s), where the orbit reaches the saddles φ* = ±"
        f"{branch.end.saddles[0]:.7f} rad (issue: ±{ISSUE_SADDLE_M}): the warning margin",
        f"τ_fall − τ_c is {m['fall_window'] * 1e3:.2f} ms. At α = 2500 Nm (above α_B) the",
        f"branch turns back to its fold of cycles at τ_fold = {big['tau_fold']:.6f} s",
        f"(DDE-BIFTOOL {DDEBIFTOOL_FOLD_2500} s), below τ_c: between the two the upright",
        "stance and a large sway coexist (bistable). Where the saturation creates no saddles",
        "the period does not diverge and τ_fall does not exist; there a supercritical branch",
        "may still fold (at (P, D) = (5, 1), α = 400 Nm, the small stable sway meets an unstable",
        "orbit at τ_fold > τ_c), and above α_B at (5, 1) the unstable orbits grow to the",
        "amplitude bound without a fold: a fall without warning.",
        "",
        "### Along P (D = 3 s⁻¹, α = 15 Nm)",
        "",
        "| P (s⁻²) | τ_c (s) | τ_fall (s) | fall window (ms) | region |",
        "|---|---|---|---|---|",
    ]
    for pv in FALL_PS:
        one = dataclasses.replace(spec0, x=Axis("P", pv, pv, 1))
        c = compute_cell(one, 0, 0)[2]
        lines.append(f"| {pv:g} | {_s(c['tau_c'])} | {_s(c['tau_fall'])} | "
                     f"{_ms(c['fall_window'])} | {REGIONS[int(c['region'])][0]} |")
    lines += [
        "",
        "### Along P (D = 7 s⁻¹, α = 15 Nm): sway that loses stability before the fall",
        "",
        "Here the small symmetric sway loses stability on the way (a real Floquet multiplier",
        "through +1 while τ grows: a symmetry-breaking branch point of the odd model, or a fold),",
        "so the fall window overstates the margin of stable sway:",
        "",
        "| P (s⁻²) | τ_c (s) | sway unstable from (s) | τ_fold (s) | τ_fall (s) | region |",
        "|---|---|---|---|---|---|",
    ]
    spec7 = dataclasses.replace(spec0, y=Axis("D", 7.0, 7.0, 1))
    for pv in FALL_PS_D7:
        one = dataclasses.replace(spec7, x=Axis("P", pv, pv, 1))
        c = compute_cell(one, 0, 0)[2]
        lines.append(f"| {pv:.4g} | {_s(c['tau_c'])} | {_s(c['tau_sway_unstable'])} | "
                     f"{_s(c['tau_fold'])} | {_s(c['tau_fall'])} | "
                     f"{REGIONS[int(c['region'])][0]} |")
    lines += [
        "",
        "### The (P, D) map at the paper's parameters",
        "",
        "`make figures` runs `python -m derive atlas --x P=5:40:40 --y D=1:7:4 --output",
        "build/atlas_pd.zarr --png docs/figures/atlas_pd.png` (on a Dask LocalCluster):",
        "",
        "![(P, D) fall atlas](figures/atlas_pd.png)",
        "",
    ]
    return lines


def build_report(reference: pathlib.Path = REFERENCE) -> str:
    """The whole audit as markdown."""
    comps = C.compare_all()
    sub = _point_m_substitution()
    lines = [
        "# Audit: the paper's printed formulas against the SymPy derivation",
        "",
        "Generated by `python -m derive audit` (`make audit`) from the checks of `derive/` — do",
        "not edit. Each printed formula (typed in `derive/paper/printed.py`) is compared with the",
        "quantity derived from the equations of motion (1), (2), (5): symbolically (the",
        "difference, exponentials e^{iω_cτ_c} written as powers of one symbol, cancels to 0)",
        f"and numerically (largest relative difference at {C.NUMERIC_POINTS} random points; the",
        f"formula agrees when it is ≤ {C.NUMERIC_RTOL:g}).",
        "",
        f"**{sum(c.agrees for c in comps)} of {len(comps)} printed formulas agree; "
        f"{sum(not c.agrees for c in comps)} differ.** Definitions that are not results "
        f"({', '.join(C.NOT_DERIVED)}) are not compared.",
        "",
        "## Every formula",
        "",
        "| equation | quantity | key | verdict | symbolic difference | max rel. difference |",
        "|---|---|---|---|---|---|",
    ]
    for c in comps:
        verdict = "agrees" if c.agrees else "**differs**"
        diff = "0" if c.symbolic_difference == 0 else "see below"
        lines.append(f"| {c.equation} | {c.quantity} | `{c.key}` | {verdict} | {diff} | "
                     f"{c.max_relative_difference:.1e} |")
    lines += ["", "## Differences", ""]
    for c in comps:
        if c.agrees:
            continue
        pf = paper.PRINTED[c.key]
        d, p = _num(c.derived, sub), _num(c.printed, sub)
        lines += [
            f"### {c.equation} — {c.quantity} (`{c.key}`)",
            "",
            "Printed (the paper's LaTeX):",
            "",
            f"$$ {pf.latex} $$",
            "",
            "Printed, as read into `derive/paper/printed.py`:",
            "",
            f"$$ {sp.latex(c.printed)} $$",
            "",
            "Derived:",
            "",
            f"$$ {sp.latex(sp.collect(sp.expand(c.derived), [sp.exp(-2 * sp.I * S.omega_c * S.tau_c), sp.exp(-sp.I * S.omega_c * S.tau_c)]))} $$",  # noqa: E501
            "",
            "Derived − printed, simplified (E_c = e^{iω_cτ_c}):",
            "",
            f"$$ {sp.latex(c.symbolic_difference)} $$",
            "",
            f"At point M's Hopf point: derived {_fmt_c(d)}, printed {_fmt_c(p)}.",
            "",
            f"Reading note: {pf.note}" if pf.note else "",
            "",
        ]
        if c.note:
            lines += [f"Normalisation of the derived side: {c.note}.", ""]
    lines += [
        "Both differences in (31) are typesetting slips: (32), (33) as printed follow from the",
        "corrected (31) and agree with the derivation (`gamma_33`, `Delta_33`, `Delta_1_33`",
        "above).",
        "",
        "## Table 2 (α = 15 Nm, F = 0.0083 kg⁻¹m⁻², P = 10 s⁻², D = 3 s⁻¹)",
        "",
        "| k_f (Nm) | τ_c printed | τ_c derived | rel. dev. | f printed (Hz) | f derived"
        " | rel. dev. | Re γ printed | Re γ derived | rel. dev. | Re Δ printed | Re Δ derived"
        " | rel. dev. | type printed | type derived |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for row in paper.TABLE_2:
        r = analyze(POINT_M.replace(kf=row.k_f))
        cells = [(row.tau_c, r.tau_c, 6), (row.freq_hz, r.freq_hz, 5),
                 (row.re_gamma, r.gamma.real, 5), (row.re_delta, r.delta.real, 3)]
        parts = [f"{row.k_f:g}"]
        for printed_v, derived_v, digits in cells:
            parts += [f"{printed_v:g}", f"{derived_v:.{digits}f}",
                      f"{(derived_v - printed_v) / abs(printed_v):+.2e}"]
        parts += [row.kind, r.criticality or "none"]
        lines.append("| " + " | ".join(parts) + " |")
    trunc = all(
        math.floor(analyze(POINT_M.replace(kf=row.k_f)).tau_c * 1e4) / 1e4 == row.tau_c
        for row in paper.TABLE_2
    )
    lines += [
        "",
        f"τ_c truncated to four decimals equals the printed value in every row: {trunc}.",
        "The printed Re Δ is larger in magnitude than the derived value by the deviations",
        "shown; it is reported, not forced.",
        "",
    ]
    tr = two_route_agreement()
    lines += [
        "## Two independent routes to γ and Δ",
        "",
        "Multiple scales (24)–(33) vs implicit differentiation of (8) for γ and a centre-manifold",
        "projection of the third derivative of the full right-hand side for Δ",
        f"(`derive/paper/normal_form.py`), at {tr.points} random physical parameter points:",
        "",
        f"* largest relative difference of γ: {_small(tr.max_rel_gamma, 1e-13)}",
        f"* largest relative difference of Δ: {_small(tr.max_rel_delta, 1e-13)}",
        "",
        "(below 1e-13 the figure is round-off, whose last digits change with any change of the",
        "arithmetic; `tests/test_two_routes.py` holds the measured values)",
        "",
        "## DDE-BIFTOOL (point M)",
        "",
        *_ddebiftool(reference),
        *_continuation_section(reference),
        *_models_section(model_rows()),
        *_fall_section(),
        "## Conventions",
        "",
        "* γ and Δ are in the scaled time T = t/τ of (22), as in Table 2; γ is per second of",
        "  delay. Re γ = τ_c Re dλ/dτ with dλ/dτ of (19); Im γ = ω_c + τ_c Im dλ/dτ.",
        "* (35) is dρ/dT in the scaled time (the paper says the original time scale); the steady",
        "  amplitude (36) is the same in either.",
        "* In (10), (11), (15), (16) the paper writes ω_c with the running delay τ.",
        "* ρ of (34)–(36) is the amplitude of φ in rad.",
        "",
    ]
    return "\n".join(x for x in lines) + "\n"
