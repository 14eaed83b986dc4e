"""Command line: ``python -m derive <subcommand>`` (console script ``hopfbal``).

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
    """argparse with a one-line error message (no usage dump) and exit status 2."""

    def error(self, message: str) -> NoReturn:
        fail(f"{self.prog}: {message}")


def _summary(result: dict) -> str:
    p = result["params"]
    lines = [
        f"model {result['model']}" if "model" in result else
        "Inverted pendulum with foot-pressure feedback, delays tau (foot) : 2 tau (position,"
        " velocity)",
        "parameters: " + ", ".join(f"{k}={v:g}" for k, v in p.items()),
        f"stable at zero delay: {'yes' if result['stable_at_zero_delay'] else 'no'}"
        f" ({result['unstable_roots_at_zero_delay']} unstable roots)",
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
        f"critical delay       tau_c  = {result['tau_c']:.8f} s"
        + ("" if "model" in result else
           f"   (2 tau_c = {2 * result['tau_c']:.6f} s position/velocity delay)"),
        f"critical frequency   omega_c = {result['omega_c']:.6f} rad/s  "
        f"(f_c = {result['freq_hz']:.5f} Hz)",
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
    return "\n".join(lines)


def _analyze_described(args: argparse.Namespace, desc, params, accel: float) -> dict:
    from derive.model_analysis import analyze_model

    if args.backend != "python":  # the model's generated C or CasADi (derive.codegen.models)
        from derive.codegen.cli import analyze_model_with_backend

        return analyze_model_with_backend(desc, params, accel, args.backend, args.tau_max)
    out = analyze_model(desc, params, accel, args.tau_max).to_json()
    out["model"] = desc.name
    return out


def _cmd_analyze(args: argparse.Namespace) -> int:
    desc, params, accel = model_from_args(args, parameters_from_args(args))
    if desc is not None:
        result = _analyze_described(args, desc, params, accel)
    elif args.backend == "python":
        from derive.analysis import analyze

        result = analyze(params, tau_max=args.tau_max).to_json()
    else:
        from derive.codegen.cli import analyze_with_backend

        result = analyze_with_backend(params, args.backend, args.tau_max)
    if not all(
        v is None or math.isfinite(v)
        for v in (result["tau_c"], result["omega_c"], result["re_gamma"], result["re_delta"])
    ):
        fail("the analysis produced a non-finite number for these parameters")
    if args.json:
        print(json.dumps(result, indent=2))
    else:
        print(_summary(result))
    return 0


def _cmd_audit(args: argparse.Namespace) -> int:
    import os
    import tempfile

    from derive.audit import build_report

    out = pathlib.Path(args.output)
    if not out.parent.is_dir():
        fail(f"output directory does not exist: {out.parent}")
    report = build_report(pathlib.Path(args.reference) if args.reference else None)
    with tempfile.NamedTemporaryFile("w", dir=out.parent, delete=False, suffix=".tmp") as fh:
        fh.write(report)
    os.replace(fh.name, out)
    print(f"wrote {out}")
    return 0


def _write_atomic(path: pathlib.Path, text: str | None = None, writer=None) -> None:
    """Write a file via a temporary file in the same folder: no partial file is left."""
    import os
    import tempfile

    if not path.parent.is_dir():
        fail(f"output directory does not exist: {path.parent}")
    with tempfile.NamedTemporaryFile("w", dir=path.parent, delete=False,
                                     suffix=path.suffix) as fh:
        tmp = pathlib.Path(fh.name)
        if text is not None:
            fh.write(text)
    try:
        if writer is not None:
            writer(tmp)
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()


def _cmd_crossings(args: argparse.Namespace) -> int:
    desc, params, accel = model_from_args(args, parameters_from_args(args))
    if desc is not None:
        from derive.model_analysis import analyze_model

        result = analyze_model(desc, params, accel, args.tau_max).to_json()
    else:
        from derive.analysis import analyze

        result = analyze(params, tau_max=args.tau_max).to_json()
    rows = result["crossings"]
    if args.json:
        extra = {"model": args.model} if args.model is not None else {}
        print(json.dumps({**extra, "params": result["params"], "tau_max": args.tau_max,
                          "stable_at_zero_delay": result["stable_at_zero_delay"],
                          "crossings": rows, "message": result["message"]}, indent=2))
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
    if model is not None and args.kind == "pd" and None in (model.delay_of("position"),
                                                            model.delay_of("velocity")):
        fail(f"model {model.name} lacks a position or velocity channel: no (P, D) chart")
    if args.format == "png" and not args.output:
        fail("--format png needs --output FILE.png")
    quiet = args.format != "png" and not args.output
    if args.kind == "pd":
        lo_p, hi_p = args.P_range
        lo_d, hi_d = args.D_range
        if not (lo_p < hi_p and lo_d < hi_d):
            fail("--P-range and --D-range need LOW < HIGH")
        with progress.status("computing the (P, D) chart", quiet=quiet):
            chart = charts.pd_chart(params, args.tau, (lo_p, hi_p), (lo_d, hi_d),
                                    args.resolution, backend=args.backend, model=model,
                                    accel=accel)
        data = {"kind": "pd", "tau": args.tau, "params": params.as_dict(),
                "static_boundary_P": chart.static_P, "P": chart.P.tolist(),
                "D": chart.D.tolist(), "unstable_roots": chart.counts.tolist()}
        header = "P,D,unstable_roots"
        csv_rows = [f"{p:.10g},{d:.10g},{int(n)}" for (i, d) in enumerate(chart.D)
                    for (p, n) in zip(chart.P, chart.counts[i], strict=True)]
    else:
        name = "kf" if args.kind == "kf-tau" else "F"
        lo, hi = args.range if args.range else ((0.0, 5000.0) if name == "kf" else (0.0, 0.05))
        if not lo < hi:
            fail("--range needs LOW < HIGH")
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
    if model is not None:
        data["model"] = model.name
        data["params"] = {**data["params"], **({"A": accel} if model.neutral else {})}
    if args.format == "json":
        text = json.dumps(data) + "\n"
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


def _range(text: str) -> tuple[float, float]:
    from derive.cli_common import finite_float

    parts = text.replace(":", ",").split(",")
    if len(parts) != 2:
        raise argparse.ArgumentTypeError(f"expected LOW,HIGH, got {text!r}")
    return finite_float(parts[0]), finite_float(parts[1])


def _resolution(text: str) -> int:
    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not an integer: {text!r}") from None
    if not 2 <= n <= 4000:
        raise argparse.ArgumentTypeError(f"must be in 2..4000, got {n}")
    return n


def build_parser() -> argparse.ArgumentParser:
    from derive.codegen.cli import add_backend_option
    from derive.codegen.cli import register as register_codegen
    from derive.numeric.cli import register as register_numeric

    parser = _Parser(
        prog="python -m derive",
        description="Symbolic stability and Hopf-bifurcation analysis of the delayed "
        "human-balance model with foot-pressure feedback (Li & Zhang). Units: s, rad, Nm.",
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
    p.add_argument("--backend", choices=("python", "c"), default="python",
                   help="pd: count roots through numpy or the generated C (default python; "
                   "with --model always the model's generated C)")
    add_model_flags(p)
    p.add_argument("--format", choices=("csv", "json", "png"), default="csv")
    p.add_argument("--output", default=None, metavar="FILE",
                   help="write to FILE (default: stdout; png needs it)")
    p.set_defaults(func=_cmd_chart)

    register_numeric(sub)
    register_codegen(sub)

    root = pathlib.Path(__file__).resolve().parents[1]
    p = sub.add_parser(
        "figures", help="reproduce Figs. 2-8 (and the model comparison) as PNG and SVG",
        description="Figures 2-8 of the paper from the derivation, the spectral root counts "
        "and the continuation, and the amplitude branches of every shipped model ('models'), "
        "into --output-dir (default docs/figures).")
    p.add_argument("--output-dir", default=str(root / "docs" / "figures"), metavar="DIR")
    p.add_argument("--only", default=None, metavar="LIST", help="e.g. 2,4,6 or models")
    p.set_defaults(func=_cmd_figures)

    p = sub.add_parser(
        "audit",
        help="write the audit report (printed formulas vs derivation) as markdown",
        description="Run every derived-vs-printed check, Table 2, the two-route agreement and "
        "the DDE-BIFTOOL Hopf-point comparison, and write the report.",
    )
    p.add_argument("--output", default=str(root / "docs" / "audit.md"),
                   help="markdown file to write (default docs/audit.md)")
    default_ref = root.parent / "shared" / "reference" / "ddebiftool_point_M.json"
    p.add_argument("--reference", default=str(default_ref) if default_ref.exists() else None,
                   help="DDE-BIFTOOL reference JSON (default ../shared/reference/...)")
    p.set_defaults(func=_cmd_audit)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return int(args.func(args))
    except KeyboardInterrupt:
        fail("interrupted")
    except BrokenPipeError:  # output piped into e.g. head: not an error of ours
        sys.stderr.close()
        return 0
    except (ValueError, ArithmeticError) as exc:
        fail(str(exc).splitlines()[0] if str(exc) else type(exc).__name__)


if __name__ == "__main__":
    sys.exit(main())
