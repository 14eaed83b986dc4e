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

from derive.cli_common import add_parameter_flags, fail, parameters_from_args, positive_float


class _Parser(argparse.ArgumentParser):
    """argparse with a one-line error message (no usage dump) and exit status 2."""

    def error(self, message: str) -> NoReturn:
        fail(f"{self.prog}: {message}")


def _summary(result: dict) -> str:
    p = result["params"]
    lines = [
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
        f"critical delay       tau_c  = {result['tau_c']:.8f} s   (2 tau_c = "
        f"{2 * result['tau_c']:.6f} s position/velocity delay)",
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


def _cmd_analyze(args: argparse.Namespace) -> int:
    params = parameters_from_args(args)
    from derive.analysis import analyze

    result = analyze(params, tau_max=args.tau_max).to_json()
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


def build_parser() -> argparse.ArgumentParser:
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
    p.set_defaults(func=_cmd_analyze)

    root = pathlib.Path(__file__).resolve().parents[1]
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
