"""Argument handling shared by every subcommand: model-parameter flags and one-line errors."""

from __future__ import annotations

import argparse
import math
import re
import sys
from typing import NoReturn

from derive.parameters import ParameterError, PhysicalParameters

#: flag -> (field of PhysicalParameters, help text with units)
PARAMETER_FLAGS: dict[str, tuple[str, str]] = {
    "--kt": ("kt", "ankle stiffness k_t in Nm (default 471)"),
    "--mg": ("mg", "body weight m g in N (default 600)"),
    "--l": ("l", "heel to centre-of-mass distance l in m (default 1)"),
    "--JA": ("JA", "inertia about the ankle J_A in kg m^2 (default 60)"),
    "--kf": ("kf", "foot torsional stiffness k_f in Nm (default 500, point M)"),
    "--F": ("F", "foot-pressure gain F = K_f/J_A in kg^-1 m^-2 (default 0.0083)"),
    "--P": ("P", "position gain P = K_p/J_A in s^-2 (default 10)"),
    "--D": ("D", "velocity gain D = K_d/J_A in s^-1 (default 3)"),
    "--alpha": ("alpha", "active torque limit alpha in Nm (default 15)"),
}


#: a number as the flags take it: ASCII decimal digits, an optional point and exponent (no
#: underscores, no other scripts' digits, which float() would also accept)
NUMBER = re.compile(r"[+-]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][+-]?[0-9]+)?")
_NON_FINITE = re.compile(r"[+-]?(?:inf|infinity|nan)", re.IGNORECASE)


def finite_float(text: str) -> float:
    """argparse type: a finite real number, written in ASCII decimal notation."""
    stripped = text.strip(" \t")
    if _NON_FINITE.fullmatch(stripped):
        raise argparse.ArgumentTypeError(f"must be finite, got {text!r}")
    if not (stripped.isascii() and NUMBER.fullmatch(stripped)):
        raise argparse.ArgumentTypeError(f"not a number: {text!r}")
    value = float(stripped)
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"must be finite, got {text!r}")
    return value


def int_in(lo: int, hi: int):  # noqa: ANN201 - an argparse type
    """argparse type: a whole number in lo..hi, written in ASCII decimal digits (int() would
    also take other scripts' digits and underscores)."""
    def parse(text: str) -> int:
        stripped = text.strip(" \t")
        if not (stripped.isascii() and re.fullmatch(r"[+-]?[0-9]+", stripped)):
            raise argparse.ArgumentTypeError(f"not an integer: {text!r}")
        value = int(stripped)
        if not lo <= value <= hi:
            raise argparse.ArgumentTypeError(f"must be in {lo}..{hi}, got {value}")
        return value

    return parse


def positive_float(text: str) -> float:
    value = finite_float(text)
    if value <= 0:
        raise argparse.ArgumentTypeError(f"must be > 0, got {text!r}")
    return value


def add_parameter_flags(parser: argparse.ArgumentParser) -> None:
    """Add the model-parameter flags (all optional; defaults are the paper's point M) and
    ``--config FILE.toml`` (flags override the file)."""
    group = parser.add_argument_group("model parameters (defaults: Table 1 and point M)")
    group.add_argument("--config", metavar="FILE.toml", default=None,
                       help="read parameters from a TOML file (keys kt, mg, l, JA, kf, F, P, D, "
                       "alpha, at top level or under [parameters]); flags override it")
    for flag, (dest, help_text) in PARAMETER_FLAGS.items():
        group.add_argument(flag, dest=f"param_{dest}", type=finite_float, default=None,
                           metavar="X", help=help_text)


def load_config(path: str) -> dict[str, float]:
    """Parameters from a TOML file: the keys of the parameter flags, either all at the top
    level or all in one [parameters] table, nothing else (a key beside the table, another
    table, a non-number is refused); read within the limits of :mod:`derive.toml_input`.
    Exits 2 with one line if it is missing or malformed."""
    from derive.toml_input import TomlInputError, parse_limited, read_limited

    try:
        data = parse_limited(read_limited(path, "config file"), f"config file {path}")
    except TomlInputError as exc:
        fail(str(exc))
    allowed = {dest for dest, _ in PARAMETER_FLAGS.values()}
    if "parameters" in data:
        beside = sorted(set(data) - {"parameters"})
        if beside:
            fail(f"{path}: {', '.join(beside)} beside the [parameters] table: put every "
                 "parameter in [parameters] or every one at the top level")
        table = data["parameters"]
        if not isinstance(table, dict):
            fail(f"{path}: [parameters] must be a table")
    else:
        table = data
    unknown = sorted(set(table) - allowed)
    if unknown:
        fail(f"{path}: unknown parameter(s) or table(s) {', '.join(unknown)}; allowed: "
             f"{', '.join(sorted(allowed))}")
    out = {}
    for key, value in table.items():
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            fail(f"{path}: parameter {key} must be a number, got {value!r}"[:200])
        try:
            number = float(value)
        except OverflowError:
            fail(f"{path}: parameter {key} is too large")
        if not math.isfinite(number):
            fail(f"{path}: parameter {key} must be finite, got {value}")
        out[key] = number
    return out


def parameters_from_args(args: argparse.Namespace) -> PhysicalParameters:
    """Build (and validate) the parameter set from the TOML file (if any) and the flags
    (which override it); exits 2 on bad input."""
    config = getattr(args, "config", None)
    changes = load_config(config) if config is not None else {}
    changes |= {
        dest: getattr(args, f"param_{dest}")
        for dest, _ in PARAMETER_FLAGS.values()
        if getattr(args, f"param_{dest}", None) is not None
    }
    try:
        return PhysicalParameters(**changes)
    except ParameterError as exc:
        fail(str(exc))


def fail(message: str) -> NoReturn:
    """One line on stderr, exit status 2, no traceback."""
    print(f"error: {message}", file=sys.stderr)
    sys.exit(2)


def add_model_flags(parser: argparse.ArgumentParser) -> None:
    """``--model NAME|FILE.toml`` (default the paper's) and ``--A`` (acceleration gain of a
    neutral model)."""
    from derive.models import DEFAULT_MODEL, shipped_models

    parser.add_argument("--model", default=DEFAULT_MODEL, metavar="NAME|FILE.toml",
                        help="a model description: a shipped one ("
                        + ", ".join(shipped_models()) + f"; default {DEFAULT_MODEL}) or a TOML "
                        "file; its defaults replace point M's, the parameter flags override them")
    parser.add_argument("--A", type=finite_float, default=None, metavar="X",
                        help="acceleration gain A = K_a/J_A of a model with acceleration "
                        "feedback (|A| < 1)")


def model_from_args(args: argparse.Namespace, params: PhysicalParameters):  # noqa: ANN201
    """(description, parameters, acceleration gain) for ``--model``: the description's
    defaults, overridden by the --config file and the flags.  Exits 2 on bad input."""
    from derive import models

    try:
        desc = models.load(args.model)
    except models.DescriptionError as exc:
        fail(str(exc))
    defaults = desc.default_values()
    given = {dest for dest, _ in PARAMETER_FLAGS.values()
             if getattr(args, f"param_{dest}", None) is not None}
    if getattr(args, "config", None) is not None:
        given |= set(load_config(args.config))
    try:
        params = params.replace(**{k: v for k, v in defaults.items()
                                   if k != "A" and k not in given})
    except ParameterError as exc:
        fail(str(exc))
    if args.A is not None and not desc.neutral:
        fail(f"--A: model {desc.name} has no acceleration channel")
    accel = args.A if args.A is not None else defaults.get("A", 0.0)
    try:
        models.check_acceleration_gain(desc, accel)
    except models.DescriptionError as exc:
        fail(str(exc))
    return desc, params, accel
