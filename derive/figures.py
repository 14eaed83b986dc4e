"""Figures 2-8 of the paper, reproduced from the derivation and the continuation, and the
amplitude of every shipped model description (``models``: docs/figures/models_amplitude).

Each ``figure_N`` returns a matplotlib Figure plus the data it shows; :func:`write_figures`
saves PNG and SVG with fixed metadata, so regenerating does not churn the files.  The number
of unstable roots written in each region of the (P, D) charts comes from the spectral method
(:mod:`derive.numeric.linear`) at one point of the region, not from the crossing count that
shades it; disagreements are returned (and would be marked with "!").
"""

from __future__ import annotations

import math
import pathlib
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field

import matplotlib
import matplotlib.ticker

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from scipy import ndimage  # noqa: E402

from derive.analysis import analyze  # noqa: E402
from derive.charts import delay_sweep, pd_chart  # noqa: E402
from derive.parameters import POINT_M, TABLE_1_TAU, PhysicalParameters  # noqa: E402

RC = {
    "font.family": "DejaVu Sans",
    "font.size": 9,
    "svg.hashsalt": "hopf-balance",
    "svg.fonttype": "path",
    "path.simplify": False,
    "figure.dpi": 100,
}
KF_VALUES = (250.0, 500.0, 1000.0, 2500.0, 5000.0)
F_VALUES = (0.002, 0.0083, 0.015, 0.025)
ALPHA_VALUES = (10.0, 15.0, 20.0, 30.0)


@dataclass
class FigureResult:
    name: str
    figure: plt.Figure
    caption: str
    checks: list[str] = field(default_factory=list)  #: disagreements found while drawing


def _label_regions(ax: plt.Axes, chart, params: PhysicalParameters,
                   spectral: Callable[[PhysicalParameters, float], int],
                   min_cells: int = 40) -> list[str]:
    problems = []
    for value in np.unique(chart.counts):
        labels, n = ndimage.label(chart.counts == value)
        for comp in range(1, n + 1):
            cells = np.argwhere(labels == comp)
            if len(cells) < min_cells:
                continue
            centre = cells.mean(axis=0)
            i, j = cells[np.argmin(np.sum((cells - centre) ** 2, axis=1))]
            p = params.replace(P=float(chart.P[j]), D=float(chart.D[i]))
            n_spec = spectral(p, chart.tau)
            text = f"{n_spec}"
            if n_spec != value:
                text += "!"
                problems.append(f"(P, D) = ({chart.P[j]:.3g}, {chart.D[i]:.3g}) at tau = "
                                f"{chart.tau:g}: spectral {n_spec}, crossing count {value}")
            ax.text(chart.P[j], chart.D[i], text, ha="center", va="center", fontsize=8,
                    color="black", bbox={"boxstyle": "round,pad=0.15", "fc": "white",
                                         "ec": "none", "alpha": 0.7})
    return problems


def _pd_panels(name: str, variants: list[tuple[str, PhysicalParameters]], caption: str,
               resolution: int,
               spectral: Callable[[PhysicalParameters, float], int]) -> FigureResult:
    cols = len(variants)
    fig, axes = plt.subplots(1, cols, figsize=(3.0 * cols, 3.2), sharey=True,
                             layout="constrained")
    checks: list[str] = []
    for ax, (title, params) in zip(np.atleast_1d(axes), variants, strict=True):
        chart = pd_chart(params, TABLE_1_TAU, resolution=resolution)
        stable = (chart.counts == 0).astype(float)
        ax.contourf(chart.P, chart.D, stable, levels=[0.5, 1.5], colors=["#b9d7ea"])
        ax.plot(chart.curve_P, chart.curve_D, color="#1f4e79", lw=0.8)
        ax.axvline(chart.static_P, color="#c0392b", lw=0.8)
        checks += _label_regions(ax, chart, params, spectral)
        ax.plot([POINT_M.P], [POINT_M.D], "k*", ms=7)
        ax.annotate("M", (POINT_M.P, POINT_M.D), xytext=(4, 4), textcoords="offset points")
        ax.set_xlim(chart.P[0], chart.P[-1])
        ax.set_ylim(chart.D[0], chart.D[-1])
        ax.set_title(title)
        ax.set_xlabel("P (s$^{-2}$)")
    np.atleast_1d(axes)[0].set_ylabel("D (s$^{-1}$)")
    return FigureResult(name, fig, caption, checks)


def figure_2(resolution: int = 300, spectral=None) -> FigureResult:
    """(P, D) stability charts for several k_f, F = 0.0083 (Fig. 2)."""
    spectral = spectral or _spectral_count
    variants = [(f"k_f = {kf:g} Nm", POINT_M.replace(kf=kf)) for kf in KF_VALUES]
    cap = (f"Fig. 2: (P, D) stability charts at tau = {TABLE_1_TAU:g} s (position and velocity "
           "delay 2 tau) for k_f = " + ", ".join(f"{v:g}" for v in KF_VALUES) + " Nm, "
           "F = 0.0083 kg^-1 m^-2, Table 1 body parameters. Shaded: stable (no root with "
           "Re > 0). Red: static boundary (12); blue: D-subdivision curve (13)-(14). Numbers: "
           "unstable roots from the spectral method at one point of each region. *: point M.")
    return _pd_panels("fig2_pd_kf", variants, cap, resolution, spectral)


def figure_3(resolution: int = 300, spectral=None) -> FigureResult:
    """(P, D) stability charts for several F, k_f = 500 (Fig. 3)."""
    spectral = spectral or _spectral_count
    variants = [(f"F = {f:g}", POINT_M.replace(F=f)) for f in F_VALUES]
    cap = (f"Fig. 3: (P, D) stability charts at tau = {TABLE_1_TAU:g} s for F = "
           + ", ".join(f"{v:g}" for v in F_VALUES) + " kg^-1 m^-2, k_f = 500 Nm; as Fig. 2.")
    return _pd_panels("fig3_pd_F", variants, cap, resolution, spectral)


def _delay_figure(name: str, sweep, xlabel: str, caption: str) -> FigureResult:
    fig, (ax_f, ax_t) = plt.subplots(1, 2, figsize=(7.0, 3.0), layout="constrained")
    ax_f.plot(sweep.values, sweep.freq_hz, color="#1f4e79")
    ax_f.set_xlabel(xlabel)
    ax_f.set_ylabel("critical frequency $\\omega_c/2\\pi$ (Hz)")
    ax_f.set_title("(a)")
    top = float(np.nanmax(sweep.tau_c)) * 1.15
    ax_t.fill_between(sweep.values, 0, sweep.tau_c, color="#b9d7ea", label="stable")
    ax_t.plot(sweep.values, sweep.tau_c, color="#1f4e79", label="$\\tau_c$")
    ax_t.set_ylim(0, top)
    ax_t.set_xlabel(xlabel)
    ax_t.set_ylabel("critical delay $\\tau_c$ (s)")
    ax_t.set_title("(b)")
    ax_t.legend(loc="upper right", frameon=False)
    for ax in (ax_f, ax_t):
        ax.set_xlim(sweep.values[0], sweep.values[-1])
    return FigureResult(name, fig, caption)


def figure_4(points: int = 201) -> FigureResult:
    """Critical frequency and delay against k_f, F = 0.0083 (Fig. 4)."""
    values = np.unique(np.concatenate([np.geomspace(0.5, 200.0, 60),
                                       np.linspace(0.0, 5000.0, points)]))
    sweep = delay_sweep(POINT_M, "kf", values)
    cap = ("Fig. 4: (a) critical frequency and (b) critical delay tau_c against the foot "
           "stiffness k_f (0-5000 Nm), F = 0.0083 kg^-1 m^-2, P = 10 s^-2, D = 3 s^-1; shaded: "
           "stable (tau < tau_c). At k_f = 0 point M lies on the static boundary (12).")
    return _delay_figure("fig4_kf_tau", sweep, "$k_f$ (Nm)", cap)


def figure_5(points: int = 201) -> FigureResult:
    """Critical frequency and delay against F, k_f = 500 (Fig. 5)."""
    sweep = delay_sweep(POINT_M, "F", np.linspace(0.0005, 0.05, points))
    cap = ("Fig. 5: (a) critical frequency and (b) critical delay tau_c against the foot "
           "feedback gain F (0.0005-0.05 kg^-1 m^-2), k_f = 500 Nm, P = 10, D = 3; shaded: "
           "stable.")
    return _delay_figure("fig5_F_tau", sweep, "F (kg$^{-1}$m$^{-2}$)", cap)


def _spectral_count(params: PhysicalParameters, tau: float) -> int:
    from derive.numeric.linear import unstable_root_count
    from derive.numeric.rhs import model_functions

    return unstable_root_count(model_functions("paper", params), tau)


def _amplitude_figure(name: str, variants: list[tuple[str, PhysicalParameters]],
                      caption: str, branch_fn) -> FigureResult:
    fig, (ax, ax_far) = plt.subplots(1, 2, figsize=(8.0, 3.2), layout="constrained")
    colors = plt.get_cmap("viridis")(np.linspace(0.0, 0.85, len(variants)))
    checks: list[str] = []
    for (label, params), color in zip(variants, colors, strict=True):
        r = analyze(params)
        if r.tau_c is None:
            checks.append(f"{label}: no Hopf point")
            continue
        branch = branch_fn(params)
        taus = np.array([p.tau for p in branch.points])
        amps = np.array([p.amplitude for p in branch.points])
        near = taus <= r.tau_c + 0.004
        t_line = np.linspace(r.tau_c, r.tau_c + 0.004, 200)
        ax.plot(t_line, [r.amplitude(t) for t in t_line], color=color, lw=1.2, label=label)
        ax.plot(taus[near], amps[near], "o", mfc="none", color=color, ms=3.5)
        ax_far.plot(taus, amps, "-", color=color, lw=1.0, label=label)
        if branch.end.tau_blowup is not None:
            ax_far.axvline(branch.end.tau_blowup, color=color, lw=0.6, ls=":")
    for a in (ax, ax_far):
        a.xaxis.set_major_locator(matplotlib.ticker.MaxNLocator(5))
    ax.set_xlabel("$\\tau$ (s)")
    ax.set_ylabel("amplitude max$|\\varphi|$ (rad)")
    ax.set_title("near $\\tau_c$: (36) lines, continuation circles")
    ax.legend(frameon=False, fontsize=7)
    ax_far.set_xlabel("$\\tau$ (s)")
    ax_far.set_title("whole branch (dotted: period blow-up)")
    return FigureResult(name, fig, caption, checks)


def _default_branch(params: PhysicalParameters):
    from derive.numeric.continuation import continue_branch
    from derive.numeric.rhs import model_functions

    return continue_branch(model_functions("paper", params))


def figure_6(branch_fn=None) -> FigureResult:
    variants = [(f"k_f = {kf:g} Nm", POINT_M.replace(kf=kf)) for kf in KF_VALUES]
    cap = ("Fig. 6: amplitude of the bifurcating periodic orbit against tau for k_f = "
           + ", ".join(f"{v:g}" for v in KF_VALUES) + " Nm (F = 0.0083, alpha = 15 Nm): lines "
           "the amplitude law (36), circles the collocation continuation of the full model "
           "(40 intervals x degree 4); right: the whole branch up to the period blow-up where "
           "the orbit meets the saddle equilibria of the torque saturation.")
    return _amplitude_figure("fig6_amplitude_kf", variants, cap, branch_fn or _default_branch)


def figure_7(branch_fn=None) -> FigureResult:
    variants = [(f"F = {f:g}", POINT_M.replace(F=f)) for f in F_VALUES]
    cap = ("Fig. 7: as Fig. 6 for F = " + ", ".join(f"{v:g}" for v in F_VALUES)
           + " kg^-1 m^-2 (k_f = 500 Nm, alpha = 15 Nm).")
    return _amplitude_figure("fig7_amplitude_F", variants, cap, branch_fn or _default_branch)


def figure_8(branch_fn=None) -> FigureResult:
    variants = [(f"alpha = {a:g} Nm", POINT_M.replace(alpha=a)) for a in ALPHA_VALUES]
    cap = ("Fig. 8: as Fig. 6 for alpha = " + ", ".join(f"{v:g}" for v in ALPHA_VALUES)
           + " Nm (k_f = 500 Nm, F = 0.0083): alpha changes the amplitude, not tau_c.")
    return _amplitude_figure("fig8_amplitude_alpha", variants, cap, branch_fn or _default_branch)


def _model_branch(name: str):
    """Analysis (frequency polynomial, gamma, Delta) and continuation of a shipped model
    description at point M with its default A."""
    from derive.numeric.continuation import ContinuationOptions, continue_branch
    from derive.numeric.linear import hopf_point
    from derive.numeric.rhs import model_functions

    model = model_functions(name, POINT_M)
    branch = continue_branch(model, ContinuationOptions(floquet=False), hopf=hopf_point(model))
    return analyze(POINT_M, 2.0, model=name), branch


def figure_models(branch_fn=None) -> FigureResult:
    """Amplitude of the periodic orbit against tau for every shipped model description:
    continuation of the full model and the amplitude law (36) of its own gamma, Delta."""
    from derive.models import shipped_models

    branch_fn = branch_fn or _model_branch
    names = shipped_models()
    fig, (ax, ax_near) = plt.subplots(1, 2, figsize=(8.0, 3.4), layout="constrained")
    colors = plt.get_cmap("tab10")(np.arange(len(names)) % 10)
    checks: list[str] = []
    saddle = None
    near = 0.004
    top = 0.0
    for name, color in zip(names, colors, strict=True):
        r, branch = branch_fn(name)
        if r.tau_c is None or r.amplitude_coefficient is None:
            checks.append(f"{name}: no supercritical or subcritical Hopf point")
            continue
        taus = np.array([p.tau for p in branch.points])
        amps = np.array([p.amplitude for p in branch.points])
        if branch.end.saddles:
            saddle = branch.end.saddles[0]
        t_law = r.tau_c + np.linspace(0.0, float(np.max(taus)) - r.tau_c, 400)
        law = r.amplitude_coefficient * np.sqrt(t_law - r.tau_c)
        keep = law <= 1.15 * float(np.max(amps))
        ax.plot(taus, amps, "-", color=color, lw=1.2, label=name)
        ax.plot(t_law[keep], law[keep], "--", color=color, lw=0.9)
        ax.plot([r.tau_c], [0.0], "^", color=color, ms=5, clip_on=False)
        sel = taus <= r.tau_c + 1.5 * near
        d_law = np.linspace(0.0, near, 200)
        ax_near.plot(1e3 * (taus[sel] - r.tau_c), amps[sel], "-", color=color, lw=1.2,
                     label=name)
        top = max(top, float(np.max(amps[taus <= r.tau_c + near])),
                  r.amplitude_coefficient * math.sqrt(near))
        ax_near.plot(1e3 * d_law, r.amplitude_coefficient * np.sqrt(d_law), "--",
                     color=color, lw=0.9)
    if saddle is not None:
        ax.axhline(saddle, color="0.4", lw=0.6, ls=":")
        ax.text(0.62, saddle, "saddle equilibria $\\varphi^*$", va="top", ha="center",
                fontsize=7, color="0.3", transform=ax.get_yaxis_transform())
    ax.set_ylim(bottom=0.0)
    ax.xaxis.set_major_locator(matplotlib.ticker.MaxNLocator(6))
    ax.set_xlabel("$\\tau$ (s)")
    ax.set_ylabel("amplitude max$|\\varphi|$ (rad)")
    ax.set_title("whole branch ($\\blacktriangle$: $\\tau_c$)")
    ax_near.legend(frameon=False, fontsize=7, loc="upper left")
    ax_near.set_xlim(0.0, 1e3 * near)
    ax_near.set_ylim(0.0, 1.25 * top)
    ax_near.set_xlabel("$\\tau - \\tau_c$ (ms)")
    ax_near.set_title("near $\\tau_c$: continuation solid, (36) dashed")
    cap = ("Amplitude of the periodic orbit against tau for every shipped model description "
           "(derive/models: " + ", ".join(names) + "; point M, alpha = 15 Nm, A = 0.1 for "
           "paper_acceleration): solid the collocation continuation of the full model "
           "(40 intervals x degree 4), dashed the amplitude law (36) with the model's own "
           "gamma, Delta; triangles tau_c; dotted the saddle equilibria of the torque "
           "saturation where the branches end.")
    return FigureResult("models_amplitude", fig, cap, checks)


ALL_FIGURES: dict[str, Callable[[], FigureResult]] = {
    "2": figure_2, "3": figure_3, "4": figure_4, "5": figure_5,
    "6": figure_6, "7": figure_7, "8": figure_8, "models": figure_models,
}


def _atomic_save(fig: plt.Figure, path: pathlib.Path, **kwargs) -> None:
    from derive.output import write_output

    write_output(path, writer=lambda tmp: fig.savefig(tmp, format=path.suffix[1:], **kwargs))


def save(result: FigureResult, directory: pathlib.Path) -> list[pathlib.Path]:
    """PNG and SVG with fixed metadata (no dates, no software versions)."""
    png = directory / f"{result.name}.png"
    svg = directory / f"{result.name}.svg"
    _atomic_save(result.figure, png, dpi=120, metadata={"Software": None})
    _atomic_save(result.figure, svg, metadata={"Date": None, "Creator": None})
    plt.close(result.figure)
    return [png, svg]


def write_figures(directory: pathlib.Path, which: Iterable[str] = tuple(ALL_FIGURES),
                  progress: Callable[[str], None] | None = None) -> list[FigureResult]:
    results = []
    with plt.rc_context(RC):
        for key in which:
            if progress:
                progress(f"figure {key}")
            res = ALL_FIGURES[key]()
            save(res, directory)
            results.append(res)
    return results


__all__ = ["ALL_FIGURES", "FigureResult", "write_figures", "math"]


def chart_png(kind: str, data: dict, path: pathlib.Path) -> None:
    """A quick PNG of ``python -m derive chart`` data."""
    with plt.rc_context(RC):
        fig, ax = plt.subplots(figsize=(4.5, 3.5), layout="constrained")
        if kind == "pd":
            counts = np.array([[np.nan if n is None else n for n in row]
                               for row in data["unstable_roots"]], dtype=float)
            m = ax.pcolormesh(data["P"], data["D"], counts, cmap="Blues_r", shading="auto")
            fig.colorbar(m, ax=ax, label="unstable roots")
            ax.set_xlabel("P (s$^{-2}$)")
            ax.set_ylabel("D (s$^{-1}$)")
            ax.set_title(f"tau = {data['tau']:g} s"
                         + (f" ({data['model']})" if data.get("model") else ""))
        else:
            name = "kf" if kind == "kf-tau" else "F"
            x = np.array(data[name], dtype=float)
            y = np.array([np.nan if v is None else v for v in data["tau_c"]], dtype=float)
            ax.fill_between(x, 0, y, color="#b9d7ea")
            ax.plot(x, y, color="#1f4e79")
            ax.set_xlabel("$k_f$ (Nm)" if name == "kf" else "F (kg$^{-1}$m$^{-2}$)")
            ax.set_ylabel("$\\tau_c$ (s)")
            if data.get("model"):
                ax.set_title(data["model"])
        fig.savefig(path, format="png", dpi=120, metadata={"Software": None})
        plt.close(fig)
