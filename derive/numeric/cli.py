"""Subcommands ``continue`` and ``roots`` of the command line (issue 4).

The main CLI imports :func:`register` and calls :func:`run`; :func:`main` runs the two
subcommands on their own (``python -m derive.numeric.cli continue --json``) for tests.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Sequence
from typing import NoReturn

from derive.cli_common import (
    add_model_flags,
    add_parameter_flags,
    fail,
    int_in,
    model_from_args,
    parameters_from_args,
    positive_float,
)

COMMANDS = ("continue", "roots")
#: the most collocation points per period (intervals x degree) ``continue`` accepts: the cost
#: of the Floquet multipliers grows like the square of it (500: ~10 s for the branch of point
#: M, 40 x 4 = 160: ~0.3 s)
MAX_MESH_POINTS = 500


def _one_line_error(message: str) -> NoReturn:
    """argparse errors as one line on stderr with exit status 2 (no usage block)."""
    fail(message)


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``continue`` and ``roots`` subcommands to a subparsers object."""
    p = subparsers.add_parser(
        "continue", help="Hopf point and periodic-orbit branch in tau (collocation)",
        description="Numerical continuation of the periodic orbits born at the Hopf point of "
                    "the full nonlinear model, with Floquet stability.")
    add_parameter_flags(p)
    p.add_argument("--tau-max", type=positive_float, default=None, metavar="T",
                   help="stop when tau exceeds T s (default: follow to the period blow-up)")
    p.add_argument("--period-max", type=positive_float, default=30.0, metavar="P",
                   help="report the branch end once the period exceeds P s (default 30; "
                        "must exceed the period at the Hopf point)")
    p.add_argument("--amplitude-max", type=positive_float, default=None, metavar="RAD",
                   help="end the branch once the amplitude max |phi| exceeds RAD rad (where "
                        "there are no saddle equilibria the orbits grow without bound; "
                        "default: no bound)")
    p.add_argument("--intervals", type=int_in(2, 2000), default=40, metavar="N",
                   help="collocation mesh intervals (default 40; intervals x degree at most "
                        f"{MAX_MESH_POINTS})")
    p.add_argument("--degree", type=int_in(1, 10), default=4, metavar="M",
                   help="polynomial degree per interval (default 4)")
    p.add_argument("--max-points", type=int_in(2, 100000), default=400, metavar="K",
                   help="stop after K points, the Hopf point included (default 400)")
    p.add_argument("--json", action="store_true", help="print JSON on stdout")
    add_model_flags(p)
    p.set_defaults(numeric_command="continue", func=run)
    p.error = _one_line_error  # type: ignore[method-assign]

    r = subparsers.add_parser(
        "roots", help="rightmost characteristic roots of the linearisation at a delay",
        description="Rightmost roots of (8) by spectral discretisation + Newton.")
    add_parameter_flags(r)
    r.add_argument("--tau", type=positive_float, required=True, metavar="T",
                   help="the base delay tau in s (the paper's delays tau and 2 tau)")
    r.add_argument("--count", type=int_in(1, 100), default=8, metavar="K",
                   help="how many roots (default 8)")
    r.add_argument("--json", action="store_true", help="print JSON on stdout")
    add_model_flags(r)
    r.set_defaults(numeric_command="roots", func=run)
    r.error = _one_line_error  # type: ignore[method-assign]


def _finite(x: float) -> float | None:
    return float(x) if math.isfinite(x) else None


class _Progress:
    """A one-line progress display on stderr (only on a terminal)."""

    def __init__(self, enabled: bool) -> None:
        self.enabled = enabled
        self.count = 0

    def __call__(self, point) -> None:  # noqa: ANN001 - BranchPoint
        self.count += 1
        if self.enabled:
            bar = "#" * min(40, self.count // 2)
            sys.stderr.write(f"\r[{bar:<40}] {self.count:4d} points  tau={point.tau:.8f} s  "
                             f"period={point.period:8.3f} s")
            sys.stderr.flush()

    def close(self) -> None:
        if self.enabled and self.count:
            sys.stderr.write("\n")


def _model(args: argparse.Namespace):  # noqa: ANN202 - ModelFunctions
    """The numeric model of --model (default the paper's) at the given parameters."""
    from derive.numeric.rhs import model_functions

    desc, params, accel = model_from_args(args, parameters_from_args(args))
    return model_functions(desc, params, accel)


def _run_continue(args: argparse.Namespace) -> int:
    points = args.intervals * args.degree
    if points > MAX_MESH_POINTS:
        fail(f"--intervals {args.intervals} --degree {args.degree} is {points} collocation "
             f"points per period; at most {MAX_MESH_POINTS} (the Floquet multipliers of "
             "every orbit cost about the square of it)")

    from derive.numeric.collocation import CollocationOptions
    from derive.numeric.continuation import (
        ContinuationOptions,
        continue_branch,
        resolution_check,
    )
    from derive.numeric.linear import NoHopfError, hopf_point

    model = _model(args)
    try:
        hopf = hopf_point(model)
    except NoHopfError as exc:
        fail(str(exc))
    if args.tau_max is not None and args.tau_max <= hopf.tau_c:
        fail(f"--tau-max {args.tau_max:g} s is not above tau_c = {hopf.tau_c:.9g} s")
    if args.period_max <= hopf.period:
        fail(f"--period-max {args.period_max:g} s is not above the period at the Hopf point, "
             f"{hopf.period:.6g} s (the branch starts there)")
    options = ContinuationOptions(
        collocation=CollocationOptions(intervals=args.intervals, degree=args.degree),
        tau_max=args.tau_max, period_max=args.period_max, amplitude_max=args.amplitude_max,
        max_points=args.max_points)
    progress = _Progress(sys.stderr.isatty())
    try:
        branch = continue_branch(model, options, hopf=hopf, progress=progress)
    finally:
        progress.close()
    mesh = f"{args.intervals} intervals x degree {args.degree}"
    if len(branch.points) == 1:
        fail(f"{mesh} is too coarse: Newton fails on the first orbit from the Hopf point "
             "(use more intervals or a higher degree; default 40 x 4)")
    resolution = resolution_check(model, branch, options)
    if resolution is not None and not resolution.resolved:
        print(f"warning: {mesh} under-resolves the orbits: halving the intervals changes the "
              f"orbit at tau = {resolution.tau:.9g} s by {resolution.amplitude_change:.1e} in "
              f"amplitude and {resolution.period_change:.1e} in period (more than 1e-4); use "
              "more intervals or a higher degree", file=sys.stderr)
    if args.json:
        out = {
            "model": model.name,
            "hopf": {"tau_c": hopf.tau_c, "omega_c": hopf.omega_c,
                     "residual": hopf.residual, "crossing_speed": hopf.crossing_speed},
            "branch": [{"tau": p.tau, "amplitude": p.amplitude, "period": p.period,
                        "floquet_max": _finite(p.floquet_max), "stable": bool(p.stable),
                        "trivial_multiplier_error": _finite(p.trivial_error),
                        "floquet_reliable": bool(p.floquet_reliable)}
                       for p in branch.points],
            "folds": [f.as_dict() for f in branch.folds],
            "stability_changes": [c.as_dict() for c in branch.changes],
            "end": _finite_end(branch.end.as_dict()),
            "resolution": None if resolution is None else {
                k: _finite(v) if isinstance(v, float) else v
                for k, v in resolution.as_dict().items()},
            "options": {"intervals": args.intervals, "degree": args.degree,
                        "tau_max": args.tau_max, "period_max": args.period_max,
                        "amplitude_max": args.amplitude_max,
                        "max_points": args.max_points},
        }
        print(json.dumps(out, indent=2, allow_nan=False))
        return 0
    print(f"Hopf point: tau_c = {hopf.tau_c:.12g} s, omega_c = {hopf.omega_c:.12g} rad/s "
          f"(|chi| = {hopf.residual:.1e})")
    print(f"{'tau (s)':>16} {'amplitude (rad)':>16} {'period (s)':>12} {'|mu|max':>10} "
          f"{'|mu_1-1|':>9} stable")
    folds = {f.index: f for f in branch.folds}
    for i, p in enumerate(branch.points):
        flag = ("yes" if p.stable else "no") + ("" if p.floquet_reliable else " (unresolved)")
        print(f"{p.tau:16.10f} {p.amplitude:16.10f} {p.period:12.6f} {p.floquet_max:10.4g} "
              f"{p.trivial_error:9.1e} {flag}" + ("  <- fold of cycles" if i in folds else ""))
    for f in branch.folds:
        print(f"fold of cycles at tau = {f.tau:.10f} s, amplitude = {f.amplitude:.8g} rad, "
              f"period = {f.period:.6g} s: " + _fold_multipliers(f))
    for c in branch.changes:
        print(f"{c.kind} at tau ~ {c.tau:.8f} s, amplitude ~ {c.amplitude:.6g} rad, period ~ "
              f"{c.period:.6g} s: Floquet multiplier {c.multiplier_before:.4g} -> "
              f"{c.multiplier_after:.4g} (|mu| {abs(c.multiplier_before):.4f} -> "
              f"{abs(c.multiplier_after):.4f})")
    end = branch.end
    print(f"end: {end.reason} at tau = {end.tau:.10f} s, period = {end.period:.4f} s, "
          f"amplitude = {end.amplitude:.6g} rad; {end.detail}"
          + ("; beyond it sway becomes a fall" if end.fall else ""))
    if end.tau_blowup is not None:
        print(f"period passes {args.period_max:g} s at tau = {end.tau_blowup:.10f} s")
    if end.saddles:
        print("saddle equilibria phi* = +-" + ", ".join(f"{x:.10f}" for x in end.saddles)
              + " rad")
    else:
        print("no saddle equilibria phi* != 0 (|phi*| <= 1.5 rad)")
    if end.saddle_roots:
        print("rightmost roots at phi*: " + ", ".join(f"{z.real:+.6f}{z.imag:+.6f}i"
                                                       for z in end.saddle_roots))
    return 0


def _finite_end(end: dict) -> dict:
    """The branch end as JSON (a NaN amplitude as null)."""
    return {k: _finite(v) if isinstance(v, float) else v for k, v in end.items()}


def _fold_multipliers(f) -> str:  # noqa: ANN001 - a Fold
    """The critical Floquet multiplier before, at and after a fold, as text."""
    def fmt(z: complex | None) -> str:
        return "?" if z is None else (f"{z.real:.6g}" if z.imag == 0 else f"{z:.4g}")

    crossing = "passes +1" if f.multiplier_crosses_one else "does not pass +1"
    return (f"Floquet multiplier {fmt(f.multiplier_before)} -> {fmt(f.multiplier_at)} -> "
            f"{fmt(f.multiplier_after)} ({crossing})")


def _run_roots(args: argparse.Namespace) -> int:
    import numpy as np

    from derive.numeric.linear import SpectralOptions, rightmost_roots

    model = _model(args)
    roots = rightmost_roots(model, args.tau, SpectralOptions(count=args.count))
    unstable = int(np.count_nonzero(roots.real > 0))
    if args.json:
        print(json.dumps({"model": model.name, "tau": args.tau, "unstable": unstable,
                          "roots": [{"re": float(z.real), "im": float(z.imag)} for z in roots]},
                         indent=2, allow_nan=False))
        return 0
    print(f"tau = {args.tau:g} s: {unstable} root(s) with Re > 0")
    for z in roots:
        print(f"  {z.real:+.12f} {z.imag:+.12f}i")
    return 0


def run(args: argparse.Namespace) -> int:
    """Run the subcommand selected by :func:`register`'s parsers; returns the exit status."""
    command = getattr(args, "numeric_command", None)
    if command == "continue":
        return _run_continue(args)
    if command == "roots":
        return _run_roots(args)
    fail(f"unknown numeric command {command!r}")


def main(argv: Sequence[str] | None = None) -> int:
    """Stand-alone entry point with only the numeric subcommands."""
    parser = argparse.ArgumentParser(prog="derive-numeric", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    register(sub)
    parser.error = _one_line_error  # type: ignore[method-assign]
    args = parser.parse_args(argv)
    return run(args)


if __name__ == "__main__":
    sys.exit(main())
