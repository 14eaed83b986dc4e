"""Command line: ``python -m derive <subcommand>`` (console script ``hopf-balance``, alias
``hopfbal``).

Every subcommand takes the model-parameter flags (defaults: Table 1 and point M).  Bad input of
any kind gives one line on stderr and exit status 2, without a traceback.
"""

from __future__ import annotations

import argparse
import json
import math
import pathlib
import sys
from collections.abc import Sequence
from typing import NoReturn

from derive.cli_common import (
    add_model_flags,
    add_parameter_flags,
    fail,
    model_from_args,
    parameters_from_args,
    positive_float,
)


class _Parser(argparse.ArgumentParser):
    """argparse with a one-line error message (no usage dump) and exit status 2; flags are
    never abbreviated (``--ta`` is not ``--tau-max``)."""

    def __init__(self, *args, **kwargs) -> None:  # noqa: ANN002, ANN003 - argparse's
        kwargs.setdefault("allow_abbrev", False)
        super().__init__(*args, **kwargs)

    def error(self, message: str) -> NoReturn:
        fail(f"{self.prog}: {message}")


def _describe(desc) -> str:  # noqa: ANN001 - a ModelDescription
    def at(n: int) -> str:
        return "tau" if n == 1 else f"{n} tau"

    chans = ", ".join(f"{c.signal} at {at(c.delay)}" for c in desc.channels)
    sat = "tanh saturation" if desc.saturation == "tanh" else "no saturation"
    return f"model {desc.name}: feedback of {chans} ({sat})"


def _summary(result: dict, desc) -> str:  # noqa: ANN001 - a ModelDescription
    p = result["params"]
    lines = [
        _describe(desc),
        "parameters: " + ", ".join(f"{k}={v:g}" for k, v in p.items()),
        "stable at zero delay: " + {True: "yes", False: "no", None: "undefined (lambda = 0 "
                                    "is a root)"}[result["stable_at_zero_delay"]]
        + f" ({result['unstable_roots_at_zero_delay']} unstable roots)",
    ]
    xs = result["crossings"]
    lines.append(f"crossings of the imaginary axis up to tau = {result['tau_max']:g} s: {len(xs)}")
    for x in xs:
        arrow = "destabilising" if x["direction"] > 0 else "stabilising"
        lines.append(f"  tau = {x['tau']:.6f} s  omega = {x['omega']:.6f} rad/s  ({arrow})")
    if result["tau_c"] is None:
        lines.append(result["message"])
        return "\n".join(lines)
    lines += [
        f"critical delay       tau_c  = {result['tau_c']:.8g} s (the base delay tau)",
        f"critical frequency   omega_c = {result['omega_c']:.6f} rad/s  "
        f"(f_c = {result['freq_hz']:.5f} Hz)",
    ]
    if result["criticality"] is None:
        lines.append(result["message"])
        return "\n".join(lines)
    lines += [
        "Hopf coefficients in scaled time T = t/tau (Table 2 convention):",
        f"  gamma = {result['re_gamma']:.6f} {result['im_gamma']:+.6f} i",
        f"  Delta = {result['re_delta']:.4f} {result['im_delta']:+.4f} i",
        f"type: {result['criticality']} Hopf bifurcation",
    ]
    if result["amplitude_coefficient"] is not None:
        lines.append(
            f"amplitude law (36): rho = {result['amplitude_coefficient']:.6f} "
            "* sqrt(tau - tau_c) rad"
        )
    if result["re_delta_geometric"] is not None:
        lines.append(f"  Re Delta = {result['re_delta_geometric']:.6g} (sin phi) "
                     f"{result['re_delta_saturation']:+.6g} (tanh, B/alpha^2 with B = "
                     f"{result['re_delta_saturation_coefficient']:.6g} Nm^2)")
    if result["alpha_bautin"] is not None:
        lines.append(f"criticality boundary: Re Delta = 0 at alpha_B = "
                     f"{result['alpha_bautin']:.6g} Nm (a Bautin point)")
    return "\n".join(lines)


def _cmd_analyze(args: argparse.Namespace) -> int:
    from derive.analysis import analyze

    desc, params, accel = model_from_args(args, parameters_from_args(args))
    result = analyze(params, args.tau_max, model=desc, accel=accel,
                     backend=args.backend).to_json()
    if not all(
        v is None or math.isfinite(v)
        for v in (result["tau_c"], result["omega_c"], result["re_gamma"], result["re_delta"])
    ):
        fail("the analysis produced a non-finite number for these parameters")
    bautin = None
    if args.bautin:
        from derive.analysis import bautin_point

        bp = bautin_point(params, args.tau_max, model=desc, accel=accel)
        bautin = None if bp is None else bp.to_json()
    if args.json:
        print(json.dumps({**result, **({"bautin": bautin} if args.bautin else {})}, indent=2,
                         allow_nan=False))
    else:
        print(_summary(result, desc))
        if args.bautin:
            print(_bautin_summary(bautin))
    return 0


def _bautin_summary(b: dict | None) -> str:
    if b is None:
        return "Bautin point: none (no Hopf point, or Re Delta has one sign for every alpha)"
    return "\n".join([
        f"Bautin point alpha_B = {b['alpha_bautin']:.8g} Nm (fifth-order normal form there):",
        f"  c_2 = {b['re_c2']:.6g} {b['im_c2']:+.6g} i (scaled time), l2 = Re c_2/Omega = "
        f"{b['l2']:.6g}",
        f"  a small fold of cycles appears for alpha {b['fold_side']} alpha_B"])


def _cmd_audit(args: argparse.Namespace) -> int:
    from derive.paper.audit import REFERENCE, build_report

    out = pathlib.Path(args.output)
    if not out.parent.is_dir():
        fail(f"output directory does not exist: {out.parent}")
    reference = pathlib.Path(args.reference) if args.reference else REFERENCE
    if not reference.is_file():
        fail(f"reference file not found: {reference}")
    _write_atomic(out, build_report(reference))
    print(f"wrote {out}")
    return 0


def _write_atomic(path: pathlib.Path, text: str | None = None, writer=None) -> None:
    """Write an output file through :func:`derive.output.write_output` (complete or untouched;
    devices and links written through; one-line errors)."""
    from derive.output import write_output

    if text is not None:
        write_output(path, text)
    else:
        write_output(path, writer=writer)


def _cmd_crossings(args: argparse.Namespace) -> int:
    from derive.analysis import analyze

    desc, params, accel = model_from_args(args, parameters_from_args(args))
    result = analyze(params, args.tau_max, model=desc, accel=accel).to_json()
    rows = result["crossings"]
    if args.json:
        print(json.dumps({"model": desc.name, "params": result["params"],
                          "tau_max": args.tau_max,
                          "stable_at_zero_delay": result["stable_at_zero_delay"],
                          "crossings": rows, "message": result["message"]}, indent=2,
                         allow_nan=False))
    else:
        print("tau_s,omega_rad_s,freq_hz,direction,branch")
        for x in rows:
            print(f"{x['tau']:.12g},{x['omega']:.12g},{x['omega'] / (2 * math.pi):.12g},"
                  f"{x['direction']},{x['branch']}")
    return 0


def _cmd_chart(args: argparse.Namespace) -> int:
    import numpy as np

    from derive import charts, progress

    model, params, accel = model_from_args(args, parameters_from_args(args))
    if args.kind == "pd" and None in (model.delay_of("position"), model.delay_of("velocity")):
        fail(f"model {model.name} lacks a position or velocity channel: no (P, D) chart")
    if args.format == "png" and not args.output:
        fail("--format png needs --output FILE.png")
    quiet = args.format != "png" and not args.output
    if args.kind == "pd":
        lo_p, hi_p = args.P_range
        lo_d, hi_d = args.D_range
        if not (lo_p < hi_p and lo_d < hi_d):
            fail("--P-range and --D-range need LOW < HIGH")
        if lo_p < 0 or lo_d < 0:
            fail("--P-range and --D-range must lie in P >= 0, D >= 0 (gains are >= 0)")
        with progress.status("computing the (P, D) chart", quiet=quiet):
            chart = charts.pd_chart(params, args.tau, (lo_p, hi_p), (lo_d, hi_d),
                                    args.resolution, model=model, accel=accel)
        counts = [[int(n) if n >= 0 else None for n in row] for row in chart.counts]
        failed = sum(n is None for row in counts for n in row)
        static = chart.static_P if math.isfinite(chart.static_P) else None
        notes = []
        if failed:
            notes.append(f"{failed} of {chart.counts.size} grid points have no unstable-root "
                         "count (null): the generated C reports a failure there (too many "
                         "crossings below tau, or non-finite values)")
        if static is None:
            notes.append("the static boundary (12) P = a + b - F_r is not finite for these "
                         "parameters (null)")
        data = {"kind": "pd", "tau": args.tau, "params": params.as_dict(),
                "static_boundary_P": static, "P": chart.P.tolist(),
                "D": chart.D.tolist(), "unstable_roots": counts, "message": "; ".join(notes)}
        header = "P,D,unstable_roots"
        csv_rows = [f"{p:.10g},{d:.10g},{'' if n is None else n}"
                    for (i, d) in enumerate(chart.D)
                    for (p, n) in zip(chart.P, counts[i], strict=True)]
        for note in notes:
            print(f"warning: {note}", file=sys.stderr)
    else:
        name = "kf" if args.kind == "kf-tau" else "F"
        lo, hi = args.range if args.range else ((0.0, 5000.0) if name == "kf" else (0.0, 0.05))
        if not lo < hi:
            fail("--range needs LOW < HIGH")
        if lo < 0:
            fail(f"--range must lie in {name} >= 0")
        values = np.linspace(lo, hi, args.points)
        sweep = charts.delay_sweep(
            params, name, values, tau_max=args.tau_max,
            progress=lambda v: progress.track(v, f"sweeping {name}", len(values), quiet=quiet),
            model=model, accel=accel)

        def fin(x: float) -> float | None:
            return float(x) if np.isfinite(x) else None

        data = {"kind": args.kind, "params": params.as_dict(), name: values.tolist(),
                "tau_c": [fin(x) for x in sweep.tau_c],
                "omega_c": [fin(x) for x in sweep.omega_c],
                "freq_hz": [fin(x) for x in sweep.freq_hz]}
        header = f"{name},tau_c_s,omega_c_rad_s,freq_hz"
        csv_rows = [",".join("" if not np.isfinite(v) else f"{v:.12g}" for v in row)
                    for row in zip(values, sweep.tau_c, sweep.omega_c, sweep.freq_hz,
                                   strict=True)]
    data["model"] = model.name
    data["params"] = {**data["params"], **({"A": accel} if model.neutral else {})}
    if args.format == "json":
        text = json.dumps(data, allow_nan=False) + "\n"
    elif args.format == "csv":
        text = "\n".join([header, *csv_rows]) + "\n"
    else:
        text = None
    if args.output:
        out = pathlib.Path(args.output)
        if text is not None:
            _write_atomic(out, text)
        else:
            from derive.figures import chart_png

            _write_atomic(out, writer=lambda tmp: chart_png(args.kind, data, tmp))
        print(f"wrote {out}", file=sys.stderr)
    else:
        sys.stdout.write(text or "")
    return 0


def _cmd_figures(args: argparse.Namespace) -> int:
    from derive import figures, progress

    which = [w.strip() for w in args.only.split(",")] if args.only else list(figures.ALL_FIGURES)
    bad = [w for w in which if w not in figures.ALL_FIGURES]
    if bad:
        fail(f"--only: no figure {', '.join(bad)}; figures are "
             f"{', '.join(figures.ALL_FIGURES)}")
    out = pathlib.Path(args.output_dir)
    if not out.is_dir():
        fail(f"output directory does not exist: {out}")
    show = progress.enabled()
    results = figures.write_figures(
        out, which, progress=(lambda m: print(m, file=sys.stderr)) if show else None)
    for r in results:
        print(f"wrote {out / r.name}.png/.svg" + (f"  CHECK: {'; '.join(r.checks)}"
                                                   if r.checks else ""))
    return 0


def _axis(text: str):  # noqa: ANN202 - an argparse type returning derive.atlas.Axis
    from derive.atlas import AtlasError, parse_axis

    try:
        return parse_axis(text)
    except AtlasError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


#: the channel an axis needs in the model (its gain does nothing without it)
_AXIS_CHANNEL = {"P": "position", "D": "velocity", "F": "foot"}


def _cmd_atlas(args: argparse.Namespace) -> int:
    from derive import progress
    from derive.atlas import MAX_CELLS, AtlasError, AtlasSpec, check_output
    from derive.models import DescriptionError, check_acceleration_gain
    from derive.parameters import ParameterError

    desc, params, accel = model_from_args(args, parameters_from_args(args))
    x, y = args.x, args.y
    if x.name == y.name:
        fail(f"--x and --y both name {x.name}: the two axes need two parameters")
    for ax in (x, y):
        if ax.name == "A" and not desc.neutral:
            fail(f"--{'x' if ax is x else 'y'} A: model {desc.name} has no acceleration channel")
        signal = _AXIS_CHANNEL.get(ax.name)
        if signal is not None and desc.delay_of(signal) is None:
            fail(f"model {desc.name} has no {signal} channel: its gain {ax.name} does nothing")
    if x.count * y.count > MAX_CELLS:
        fail(f"{x.count} x {y.count} cells; at most {MAX_CELLS}")
    spec = AtlasSpec(model=desc, params=params.as_dict(), accel=accel, tau_max=args.tau_max,
                     x=x, y=y)
    for xv in (x.start, x.stop):
        for yv in (y.start, y.stop):
            try:
                _, a = spec.cell_parameters(xv, yv)
                check_acceleration_gain(desc, a)
            except (ParameterError, DescriptionError) as exc:
                fail(f"at {x.name}={xv:g}, {y.name}={yv:g}: {exc}")
    out = pathlib.Path(args.output)
    png = pathlib.Path(args.png) if args.png else None
    if png is not None and (png.suffix != ".png" or not png.parent.is_dir()):
        fail(f"--png needs FILE.png in an existing folder, got {args.png!r}")
    try:
        check_output(out, spec)
    except AtlasError as exc:
        fail(str(exc))
    from derive.atlas import atlas_png, run_atlas

    show = progress.enabled()

    def bar(stream, total):  # noqa: ANN001, ANN202
        return progress.track(stream, "atlas cells", total=total, quiet=not show)

    try:
        summary = run_atlas(spec, out, scheduler=args.scheduler, workers=args.workers,
                            progress=bar)
    except AtlasError as exc:
        fail(str(exc))
    print(f"atlas: {summary.cells} cells, {summary.already} already written, "
          f"{summary.computed} computed in {summary.seconds:.2f} s (run {summary.run})",
          file=sys.stderr)
    if png is not None:
        _write_atomic(png, writer=lambda tmp: atlas_png(out, tmp))
        print(f"wrote {png}")
    print(f"wrote {out}")
    return 0


def _range(text: str) -> tuple[float, float]:
    from derive.cli_common import finite_float

    parts = text.replace(":", ",").split(",")
    if len(parts) != 2:
        raise argparse.ArgumentTypeError(f"expected LOW,HIGH, got {text!r}")
    return finite_float(parts[0]), finite_float(parts[1])


def _resolution(text: str) -> int:
    from derive.cli_common import int_in

    return int_in(2, 4000)(text)


def add_backend_option(parser: argparse.ArgumentParser) -> None:
    """``--backend python|c|casadi`` for the ``analyze`` subcommand."""
    from derive.backends import BACKENDS

    parser.add_argument("--backend", choices=BACKENDS, default="python",
                        help="evaluate through the lambdified SymPy (python, default), the "
                             "compiled generated C (c) or the generated CasADi functions")


def build_parser() -> argparse.ArgumentParser:
    from derive.codegen.cli import register as register_codegen
    from derive.numeric.cli import register as register_numeric

    parser = _Parser(
        prog="python -m derive",
        description="Symbolic stability and Hopf-bifurcation analysis of delayed human-balance "
        "models (default: the paper's, Li & Zhang, with foot-pressure feedback). Units: s, rad, "
        "Nm.",
    )
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    p = sub.add_parser(
        "analyze",
        help="crossings, critical delay, Hopf coefficients and amplitude law",
        description="Evaluate the derived expressions: all imaginary-axis crossings (tau, "
        "omega, direction) up to --tau-max, the first loss of stability tau_c (s), omega_c "
        "(rad/s), gamma and Delta in scaled time T = t/tau, criticality, amplitude law (36).",
    )
    add_parameter_flags(p)
    p.add_argument("--tau-max", type=positive_float, default=1.0, metavar="S",
                   help="largest foot-pressure delay tau searched for crossings, s (default 1)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--bautin", action="store_true",
                   help="also the Bautin point alpha_B (Nm) with the fifth-order normal form "
                   "there: c_2, l2 and on which side of alpha_B folds of cycles appear (JSON key "
                   "bautin; derived on first use, about 10 s a model)")
    add_backend_option(p)
    add_model_flags(p)
    p.set_defaults(func=_cmd_analyze)

    p = sub.add_parser(
        "crossings", help="all imaginary-axis crossings (tau, omega, direction) up to --tau-max",
        description="Crossings of the imaginary axis from (17), (18), directions from (19); CSV "
        "(tau in s, omega in rad/s) or --json.")
    add_parameter_flags(p)
    p.add_argument("--tau-max", type=positive_float, default=1.0, metavar="S",
                   help="largest tau searched, s (default 1)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    add_model_flags(p)
    p.set_defaults(func=_cmd_crossings)

    p = sub.add_parser(
        "chart", help="stability chart data: pd | kf-tau | F-tau (CSV, JSON or PNG)",
        description="pd: number of unstable roots on a (P, D) grid at delay --tau (Figs. 2, 3; "
        "P in s^-2, D in s^-1). kf-tau / F-tau: tau_c (s), omega_c (rad/s) and f_c (Hz) "
        "against k_f (Nm) or F (kg^-1 m^-2) (Figs. 4, 5).")
    p.add_argument("kind", choices=("pd", "kf-tau", "F-tau"))
    add_parameter_flags(p)
    p.add_argument("--tau", type=positive_float, default=0.1, metavar="S",
                   help="pd: the delay tau, s (default 0.1, Table 1)")
    p.add_argument("--P-range", type=_range, default=(0.0, 40.0), metavar="LOW,HIGH",
                   help="pd: P axis, s^-2 (default 0,40)")
    p.add_argument("--D-range", type=_range, default=(0.0, 15.0), metavar="LOW,HIGH",
                   help="pd: D axis, s^-1 (default 0,15)")
    p.add_argument("--resolution", type=_resolution, default=200, metavar="N",
                   help="pd: grid points per axis (default 200)")
    p.add_argument("--range", type=_range, default=None, metavar="LOW,HIGH",
                   help="kf-tau / F-tau: sweep range (default 0,5000 Nm or 0,0.05)")
    p.add_argument("--points", type=_resolution, default=101, metavar="N",
                   help="kf-tau / F-tau: sweep points (default 101)")
    p.add_argument("--tau-max", type=positive_float, default=1.0, metavar="S",
                   help="kf-tau / F-tau: largest tau searched, s (default 1)")
    add_model_flags(p)
    p.add_argument("--format", choices=("csv", "json", "png"), default="csv")
    p.add_argument("--output", default=None, metavar="FILE",
                   help="write to FILE (default: stdout; png needs it)")
    p.set_defaults(func=_cmd_chart)

    register_numeric(sub)
    register_codegen(sub)

    from derive.cli_common import int_in

    p = sub.add_parser(
        "atlas", help="fall atlas over two parameters: tau_c, criticality, fold, fall delay "
        "(Zarr, on Dask)",
        description="Per cell of a grid over two parameters (P s^-2, D s^-1, kf Nm, F "
        "kg^-1 m^-2, alpha Nm, A): tau_c (s), omega_c (rad/s), Re gamma, Re Delta, alpha_bautin "
        "(Nm), tau_fold (s), tau_fall (s), fall_window = tau_fall - tau_c (s) and the region, "
        "computed on dask.distributed (a LocalCluster, or --scheduler) into an xarray Dataset "
        "in a Zarr store; a stopped run started again computes only the missing cells.")
    p.add_argument("--x", type=_axis, required=True, metavar="NAME=START:STOP:COUNT",
                   help="first axis: NAME one of P, D, kf, F, alpha, A")
    p.add_argument("--y", type=_axis, required=True, metavar="NAME=START:STOP:COUNT",
                   help="second axis")
    p.add_argument("--output", required=True, metavar="PATH.zarr",
                   help="the Zarr store (created; an atlas store of the same run is resumed)")
    add_parameter_flags(p)
    p.add_argument("--tau-max", type=positive_float, default=1.0, metavar="S",
                   help="largest delay searched for the loss of stability, s (default 1)")
    p.add_argument("--scheduler", default=None, metavar="ADDRESS",
                   help="a running Dask scheduler (e.g. tcp://127.0.0.1:8786); default: a "
                   "LocalCluster on this machine's cores")
    p.add_argument("--workers", type=int_in(0, 1024), default=None, metavar="N",
                   help="LocalCluster worker processes (default: the CPUs); 0: compute in "
                   "this process, without Dask")
    p.add_argument("--png", default=None, metavar="FILE.png",
                   help="also draw the maps (region, tau_c, fall window, tau_fold, Re Delta, "
                   "alpha_B) into FILE.png")
    add_model_flags(p)
    p.set_defaults(func=_cmd_atlas)

    p = sub.add_parser(
        "figures", help="reproduce Figs. 2-8 (and the model comparison) as PNG and SVG",
        description="Figures 2-8 of the paper from the derivation, the spectral root counts "
        "and the continuation, and the amplitude branches of every shipped model ('models'), "
        "into --output-dir (default docs/figures).")
    p.add_argument("--output-dir", default=str(pathlib.Path("docs") / "figures"), metavar="DIR",
                   help="where to write (default docs/figures in the working directory)")
    p.add_argument("--only", default=None, metavar="LIST", help="e.g. 2,4,6 or models")
    p.set_defaults(func=_cmd_figures)

    p = sub.add_parser(
        "audit",
        help="write the audit report (printed formulas vs derivation) as markdown",
        description="Run every derived-vs-printed check, Table 2, the two-route agreement and "
        "the DDE-BIFTOOL Hopf-point comparison, and write the report.",
    )
    p.add_argument("--output", default=str(pathlib.Path("docs") / "audit.md"),
                   help="markdown file to write (default docs/audit.md in the working "
                   "directory)")
    p.add_argument("--reference", default=None, metavar="FILE.json",
                   help="DDE-BIFTOOL reference JSON (default: the one shipped with the audit, "
                   "derive/paper/reference/ddebiftool_point_M.json)")
    p.set_defaults(func=_cmd_audit)
    return parser


def _terminated(signum: int, frame: object) -> NoReturn:  # noqa: ARG001 - signal handler
    raise KeyboardInterrupt


def _flush_stdout() -> None:
    """Flush stdout now, so that a write error (a full disk, /dev/full) is one line and exit
    status 2 rather than a message at interpreter exit; what could not be written is dropped."""
    import os

    try:
        sys.stdout.flush()
    except BrokenPipeError:
        raise
    except OSError as exc:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
        fail(f"cannot write the output: {exc.strerror or type(exc).__name__}")


def main(argv: Sequence[str] | None = None) -> int:
    import signal

    args = build_parser().parse_args(argv)
    if argv is None and signal.getsignal(signal.SIGTERM) is signal.SIG_DFL:  # the command
        signal.signal(signal.SIGTERM, _terminated)  # temporary files are removed on the way
    try:
        code = int(args.func(args))
        _flush_stdout()
        return code
    except KeyboardInterrupt:
        fail("interrupted")
    except BrokenPipeError:  # output piped into e.g. head: not an error of ours
        import os

        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
        return 0
    except OSError as exc:  # a file or folder that cannot be read or written
        where = f"{exc.filename}: " if exc.filename else ""
        fail(f"{where}{exc.strerror or str(exc).splitlines()[0] or type(exc).__name__}")
    except (ValueError, ArithmeticError, RecursionError, MemoryError) as exc:
        fail(str(exc).splitlines()[0] if str(exc) else type(exc).__name__)


if __name__ == "__main__":
    sys.exit(main())
