"""Command-line wiring of the code generation (issue 3).

* :func:`register` adds the ``derive`` subcommand to the main parser: regenerate generated/
  next to the package (``--output DIR`` writes elsewhere, ``--check`` compares instead and
  fails with a diff and the command to run; ``--model NAME|FILE.toml`` only one model's
  folder).
* :func:`analyze_model_with_backend` does ``analyze --model`` through a model's generated C
  or CasADi.
* :func:`analyze_with_backend` computes the ``analyze`` JSON through the generated C
  (``"c"``) or the generated CasADi functions (``"casadi"``).
* ``python -m derive.codegen`` runs the ``derive`` subcommand on its own.
"""

from __future__ import annotations

import argparse
import difflib
import math
import sys
import tempfile
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from derive.parameters import PhysicalParameters

REGENERATE_COMMAND = "make derive  (or: python -m derive derive)"


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``derive`` subcommand (regenerate generated/) to a subparsers object."""
    p = subparsers.add_parser(
        "derive", help="regenerate generated/ (C and CasADi) from the templates",
        description="Render templates/ with the derived expressions into generated/.")
    p.add_argument("--output", type=Path, default=None, metavar="DIR",
                   help="write into DIR instead of the repository's generated/")
    p.add_argument("--check", action="store_true",
                   help="do not write: regenerate into a temporary directory and fail with a "
                        "diff if generated/ (or --output DIR) is stale")
    p.add_argument("--model", default=None, metavar="NAME|FILE.toml",
                   help="only the folder <name>/ of one model description (a shipped name or a "
                        "TOML file, see derive/models/), under --output DIR or generated/")
    p.set_defaults(func=run_derive)


def _tree(root: Path) -> dict[str, bytes]:
    return {str(f.relative_to(root)): f.read_bytes() for f in sorted(root.rglob("*"))
            if f.is_file() and "__pycache__" not in f.parts}


def compare_trees(expected: Path, actual: Path) -> list[str]:
    """Unified diffs (and missing/extra files) between two directory trees, both ways."""
    a, b = _tree(expected), _tree(actual)
    out: list[str] = []
    for rel in sorted(set(a) | set(b)):
        if rel not in b:
            out.append(f"missing in {actual}: {rel}")
        elif rel not in a:
            out.append(f"extra in {actual} (not generated): {rel}")
        elif a[rel] != b[rel]:
            diff = difflib.unified_diff(
                b[rel].decode("utf-8", "replace").splitlines(keepends=True),
                a[rel].decode("utf-8", "replace").splitlines(keepends=True),
                fromfile=f"{actual}/{rel}", tofile=f"regenerated/{rel}", n=2)
            out.append("".join(diff))
    return out


def _run_derive_model(args: argparse.Namespace, target: Path) -> int:
    """``derive --model``: write (or --check) one model's folder under ``target``."""
    from derive import description
    from derive.codegen.generate import model_files, write_files
    from derive.codegen.models import c_prefix

    if not Path(target).is_dir():
        raise ValueError(f"output directory does not exist: {target}")
    desc = description.load(args.model)
    prefix = c_prefix(desc)
    files = model_files([desc])
    if not args.check:
        write_files(files, Path(target))
        print(f"wrote {len(files)} files under {Path(target) / prefix}")
        return 0
    with tempfile.TemporaryDirectory() as tmp:
        write_files(files, Path(tmp))
        problems = compare_trees(Path(tmp) / prefix, Path(target) / prefix) \
            if (Path(target) / prefix).is_dir() else [f"missing: {Path(target) / prefix}"]
    if problems:
        sys.stdout.write("\n".join(problems) + "\n")
        print(f"error: {Path(target) / prefix} is stale; run: python -m derive derive --model "
              f"{args.model}" + (f" --output {args.output}" if args.output else ""),
              file=sys.stderr)
        return 1
    print(f"{Path(target) / prefix} is up to date")
    return 0


def run_derive(args: argparse.Namespace) -> int:
    from derive.codegen.generate import GENERATED_DIR, generate

    target = args.output if args.output is not None else GENERATED_DIR
    if getattr(args, "model", None) is not None:
        return _run_derive_model(args, target)
    if not args.check:
        files = generate(target)
        print(f"wrote {len(files)} files under {target}")
        extra = sorted(set(_tree(Path(target))) - set(files))
        for rel in extra:
            print(f"warning: {target}/{rel} is not generated any more; remove it", file=sys.stderr)
        return 0
    with tempfile.TemporaryDirectory() as tmp:
        generate(Path(tmp))
        problems = compare_trees(Path(tmp), Path(target))
    if problems:
        sys.stdout.write("\n".join(problems) + "\n")
        print(f"error: {target} is stale; run: {REGENERATE_COMMAND}", file=sys.stderr)
        return 1
    print(f"{target} is up to date")
    return 0


# --- analyze through a generated backend ---------------------------------------------------
def _stable_intervals(n0: int, crossings: list[dict]) -> list[list[float | None]]:
    n, start = n0, (0.0 if n0 == 0 else None)
    out: list[list[float | None]] = []
    for x in crossings:
        n_new = n + 2 * x["direction"]
        if n == 0 and n_new > 0:
            out.append([start if start is not None else 0.0, x["tau"]])
        if n > 0 and n_new == 0:
            start = x["tau"]
        n = n_new
    if n == 0:
        out.append([start if start is not None else 0.0, None])
    return out


def _on_static_boundary(params: PhysicalParameters, a: float, b: float, f_r: float) -> bool:
    """P = a + b - F_r (12): lambda = 0 is a root for every delay (same test as analysis)."""
    c0 = params.P + f_r - a - b
    return abs(c0) <= 1e-12 * (abs(params.P) + abs(a + b))


def _static_result(params: PhysicalParameters, tau_max: float, n0: int,
                   backend: str) -> dict[str, Any]:
    out = _result(params, tau_max, n0, [], None, backend)
    out.update(stable_at_zero_delay=False, stable_intervals=[], on_static_boundary=True,
               message="on the static boundary (12), P = a + b - F_r: lambda = 0 is a root "
                       "for every delay (no Hopf point)")
    return out


def _result(params: PhysicalParameters, tau_max: float, n0: int, crossings: list[dict],
            hopf: dict | None, backend: str) -> dict[str, Any]:
    base: dict[str, Any] = {
        "backend": backend,
        "params": params.as_dict(),
        "tau_max": tau_max,
        "stable_at_zero_delay": n0 == 0,
        "unstable_roots_at_zero_delay": n0,
        "tau_c": None, "omega_c": None, "freq_hz": None,
        "re_gamma": None, "im_gamma": None, "re_delta": None, "im_delta": None,
        "criticality": None, "amplitude_coefficient": None,
        "crossings": [{"tau": x["tau"], "omega": x["omega"], "direction": int(x["direction"]),
                       "branch": int(x["branch"])} for x in crossings],
        "stable_intervals": _stable_intervals(n0, crossings),
        "on_static_boundary": False,
    }
    if hopf is None:
        base["message"] = (f"no loss of stability for 0 < tau <= {tau_max} s" if n0 == 0 else
                           f"unstable at zero delay ({n0} unstable roots) and no loss of "
                           f"stability after a stable interval up to {tau_max} s")
        return base
    g_re, d_re = hopf["re_gamma"], hopf["re_delta"]
    kind = "supercritical" if d_re < 0 else "subcritical"
    base.update(
        tau_c=hopf["tau_c"], omega_c=hopf["omega_c"], freq_hz=hopf["omega_c"] / (2 * math.pi),
        re_gamma=g_re, im_gamma=hopf["im_gamma"], re_delta=d_re, im_delta=hopf["im_delta"],
        criticality=kind,
        amplitude_coefficient=2 * math.sqrt(-g_re / d_re) if g_re * d_re < 0 else None,
        message=f"first loss of stability at tau_c = {hopf['tau_c']:.6f} s ({kind} Hopf)",
    )
    return base


def _analyze_c(params: PhysicalParameters, tau_max: float) -> dict[str, Any]:
    from derive.codegen.loader import BalanceError, load

    lib = load()
    n0 = lib.unstable_roots_at_zero_delay(params)
    d = lib.call("balance_derived_parameters", params)
    if not d.ok:
        raise BalanceError("balance_derived_parameters", d.status, d.name)
    if _on_static_boundary(params, d.values["a"], d.values["b"], d.values["F_r"]):
        return _static_result(params, tau_max, n0, "c")
    st, xs = lib.crossings(params, tau_max)
    if st != 0:
        raise BalanceError("balance_crossings", st, lib.status_name(st))
    st, hopf = lib.hopf_point(params, tau_max)
    if st not in (0, 5):  # 5: NO_CROSSING
        raise BalanceError("balance_hopf_point", st, lib.status_name(st))
    return _result(params, tau_max, n0, xs, hopf if st == 0 else None, "c")


def _analyze_casadi(params: PhysicalParameters, tau_max: float) -> dict[str, Any]:
    from derive.codegen import casadi_backend

    a, b, _, f_r = casadi_backend.call("derived_parameters", casadi_backend.pvec(params))
    if _on_static_boundary(params, a, b, f_r):
        return _static_result(params, tau_max,
                              casadi_backend.unstable_roots_at_zero_delay(params), "casadi")
    n0, xs, hopf = casadi_backend.hopf_analysis(params, tau_max)
    return _result(params, tau_max, n0, xs, hopf, "casadi")


def analyze_with_backend(params: PhysicalParameters, backend: str,
                         tau_max: float = 1.0) -> dict[str, Any]:
    """The ``analyze`` JSON (issue 2 keys) computed through the generated C or CasADi.

    Keys: tau_c, omega_c, freq_hz, re_gamma, im_gamma, re_delta, im_delta, criticality,
    crossings [{tau, omega, direction, branch}], stable_at_zero_delay, plus params, tau_max,
    unstable_roots_at_zero_delay, stable_intervals, amplitude_coefficient, message, backend.
    """
    if not (math.isfinite(tau_max) and tau_max > 0):
        raise ValueError(f"tau_max must be a finite number > 0, got {tau_max}")
    if backend == "c":
        from derive.codegen.loader import BuildError

        try:
            return _analyze_c(params, tau_max)
        except BuildError as exc:
            raise BuildError("cannot build the C backend: " + str(exc).splitlines()[0]) from exc
    if backend == "casadi":
        return _analyze_casadi(params, tau_max)
    raise ValueError(f"unknown backend {backend!r} (expected 'c' or 'casadi')")


def analyze_model_with_backend(desc: Any, params: PhysicalParameters, accel: float,
                               backend: str, tau_max: float = 1.0) -> dict[str, Any]:
    """``analyze --model`` through a model's generated C (``"c"``) or CasADi (``"casadi"``):
    the JSON of :func:`derive.model_analysis.analyze_model` (same keys, the same stability
    walk and messages) plus ``model`` and ``backend``, and ``gamma_direct``/``delta_direct``
    (re, im) of the direct route."""
    from derive.analysis import Crossing, HopfAnalysis, _no_loss_message, stability_walk
    from derive.description import check_acceleration_gain

    if not (math.isfinite(tau_max) and tau_max > 0):
        raise ValueError(f"tau_max must be a finite number > 0, got {tau_max}")
    check_acceleration_gain(desc, accel)
    if backend == "c":
        from derive.codegen.loader import BalanceError, BuildError, load_model

        try:
            lib = load_model(desc)
        except BuildError as exc:
            raise BuildError("cannot build the C backend: " + str(exc).splitlines()[0]) from exc
        n0 = lib.unstable_roots_at_zero_delay(params, accel)
        st, rows = lib.crossings(params, tau_max, A=accel)
        if st != 0:
            raise BalanceError(f"{lib.prefix}_crossings", st, lib.status_name(st))
        st, hopf = lib.hopf_point(params, tau_max, A=accel)
        if st not in (0, 5):  # 5: NO_CROSSING
            raise BalanceError(f"{lib.prefix}_hopf_point", st, lib.status_name(st))
    elif backend == "casadi":
        from derive.codegen.casadi_backend import model_functions

        n0, rows, hopf = model_functions(desc).hopf_analysis(params, accel, tau_max)
        st = 0 if hopf is not None else 5
    else:
        raise ValueError(f"unknown backend {backend!r} (expected 'c' or 'casadi')")
    xs = [Crossing(x["tau"], x["omega"], int(x["direction"]), int(x["branch"]),
                   x["re_dlambda_dtau"]) for x in rows]
    intervals, first = stability_walk(n0, xs)
    base: dict[str, Any] = dict(
        params={**params.as_dict(), **({"A": accel} if desc.neutral else {})},
        tau_max=tau_max, stable_at_zero_delay=n0 == 0, unstable_roots_at_zero_delay=n0,
        crossings=xs, stable_intervals=intervals)
    extra: dict[str, Any] = {}
    if first is None or st != 0:
        result = HopfAnalysis(**base, message=_no_loss_message(n0, intervals, tau_max))
    else:
        g = complex(hopf["re_gamma"], hopf["im_gamma"])
        d = complex(hopf["re_delta"], hopf["im_delta"])
        gd = complex(hopf["re_gamma_direct"], hopf["im_gamma_direct"])
        dd = complex(hopf["re_delta_direct"], hopf["im_delta_direct"])
        kind = "supercritical" if d.real < 0 else "subcritical"
        coeff = 2 * math.sqrt(-g.real / d.real) if g.real * d.real < 0 else None
        result = HopfAnalysis(**base, tau_c=hopf["tau_c"], omega_c=hopf["omega_c"],
                              freq_hz=hopf["omega_c"] / (2 * math.pi), gamma=g, delta=d,
                              gamma_direct=gd, delta_direct=dd, criticality=kind,
                              amplitude_coefficient=coeff,
                              message=f"model {desc.name}: first loss of stability at tau_c = "
                              f"{hopf['tau_c']:.6f} s ({kind} Hopf)")
        extra = {"gamma_direct": [gd.real, gd.imag], "delta_direct": [dd.real, dd.imag]}
    out = result.to_json()
    out.update(extra, model=desc.name, backend=backend)
    return out


BACKENDS = ("python", "c", "casadi")


def add_backend_option(parser: argparse.ArgumentParser) -> None:
    """``--backend python|c|casadi`` for the ``analyze`` subcommand."""
    parser.add_argument("--backend", choices=BACKENDS, default="python",
                        help="evaluate through the lambdified SymPy (python, default), the "
                             "compiled generated C (c) or the generated CasADi functions")


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m derive.codegen")
    sub = parser.add_subparsers(dest="command", required=True)
    register(sub)
    args = parser.parse_args(argv)
    try:
        return int(args.func(args))
    except ValueError as exc:  # DescriptionError, BuildError, bad output directory
        print(f"error: {str(exc).splitlines()[0]}", file=sys.stderr)
        return 2
