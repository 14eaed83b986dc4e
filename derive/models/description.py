"""Model descriptions: which feedback channels, with which delays, and which saturation.

The paper's model is one description (``paper``: foot pressure at tau, position and velocity
at 2 tau, tanh saturation).  A description names each feedback channel of the control torque

    Q = alpha tanh(u / alpha)   (or Q = u without saturation),
    u = J_A [P phi(t - n_p tau) + D phi'(t - n_d tau) + A phi''(t - n_a tau) + F M_f(t - n_f tau)]

by its signal, its normalised gain (P, D, A, F = K / J_A) and its delay as an integer multiple
of the base delay tau.  Descriptions are plain data, loadable from TOML; the shipped ones live
in ``derive/models/*.toml`` (package data).  Delayed acceleration feedback (reference [12] of
the paper) makes the equation neutral.
"""

from __future__ import annotations

import importlib.resources
import keyword
import math
import pathlib
import re
from dataclasses import dataclass, field
from functools import cache

import sympy as sp

from derive import symbols as S

SIGNALS = ("position", "velocity", "acceleration", "foot")
#: the normalised gain symbol of each signal
GAIN_OF_SIGNAL = {"position": "P", "velocity": "D", "acceleration": "A", "foot": "F"}
#: acceleration gain A = K_a / J_A (dimensionless)
A_gain = sp.Symbol("A", real=True)
GAIN_SYMBOLS = {"P": S.P, "D": S.D, "A": A_gain, "F": S.F}
#: the shipped descriptions (package data of derive.models)
MODELS_DIR = pathlib.Path(str(importlib.resources.files("derive.models")))
#: the model every command uses unless told otherwise
DEFAULT_MODEL = "paper"
BODY_KEYS = ("kt", "mg", "l", "JA", "kf", "alpha")


class DescriptionError(ValueError):
    """A model description that cannot be used (one line, for the command line)."""


#: C keywords (C99 and C11) and the runtime's names: never a model's name
C_KEYWORDS = frozenset({
    "auto", "break", "case", "char", "const", "continue", "default", "do", "double", "else",
    "enum", "extern", "float", "for", "goto", "if", "inline", "int", "long", "register",
    "restrict", "return", "short", "signed", "sizeof", "static", "struct", "switch",
    "typedef", "union", "unsigned", "void", "volatile", "while", "_bool", "_complex",
    "_imaginary", "_alignas", "_alignof", "_atomic", "_generic", "_noreturn",
    "_static_assert", "_thread_local", "asm"})
#: standard C and POSIX headers: a model named like one would generate <name>.h, which its
#: own folder puts ahead of the system header (``math`` would hide <math.h>)
HEADER_NAMES = frozenset({
    "assert", "complex", "ctype", "errno", "fenv", "float", "inttypes", "iso646", "limits",
    "locale", "math", "setjmp", "signal", "stdalign", "stdarg", "stdatomic", "stdbool",
    "stddef", "stdint", "stdio", "stdlib", "stdnoreturn", "string", "tgmath", "threads",
    "time", "uchar", "wchar", "wctype", "aio", "arpa", "cpio", "dirent", "dlfcn", "fcntl",
    "fmtmsg", "fnmatch", "ftw", "glob", "grp", "iconv", "langinfo", "libgen", "monetary",
    "mqueue", "ndbm", "net", "netdb", "netinet", "nl_types", "poll", "pthread", "pwd",
    "regex", "sched", "search", "semaphore", "spawn", "strings", "stropts", "sys",
    "syslog", "tar", "termios", "trace", "ulimit", "unistd", "utime", "utmpx", "wordexp",
    "alloca", "malloc", "memory", "features", "endian", "byteswap", "stdckdint",
    "stdbit"})
RESERVED_NAMES = C_KEYWORDS | HEADER_NAMES | {"hb", "runtime"}
#: a summary is plain text of these characters (no quotes, backslashes or control characters,
#: so it can never close a C comment or a Python string), at most SUMMARY_LENGTH of them
SUMMARY_CHARACTERS = re.compile(r"[A-Za-z0-9 .,;:()+*/\-=<>'_^%!?\[\]]*")
SUMMARY_LENGTH = 200


def check_name(name: object) -> str:
    """The one check of a model's name, which names its generated C (prefix, folder, header):
    a C identifier of at most 40 characters that is not a C keyword, not the name of a C or
    POSIX header, not 'runtime' or 'hb' and does not start with 'hb_' (case-insensitive)."""
    if not (isinstance(name, str) and re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]{0,39}", name)) \
            or name.lower() in RESERVED_NAMES or keyword.iskeyword(name) \
            or name.lower().startswith("hb_"):
        raise DescriptionError(
            f"model name {name!r} cannot name generated code: it must be a C identifier "
            "(letters, digits, _; not starting with a digit; at most 40 characters; not a C "
            "keyword, not a C or POSIX header name such as math or stdio, not 'runtime', "
            "'hb' or starting with 'hb_')")
    return name


def check_summary(name: str, summary: object) -> str:
    """A summary is one line of plain text (:data:`SUMMARY_CHARACTERS`); it is not copied into
    generated code, and this keeps it harmless if it ever is."""
    if not isinstance(summary, str) or len(summary) > SUMMARY_LENGTH \
            or not SUMMARY_CHARACTERS.fullmatch(summary) or "*/" in summary \
            or "/*" in summary:
        raise DescriptionError(
            f"model {name!r}: summary must be one line of at most {SUMMARY_LENGTH} letters, "
            "digits, spaces and .,;:()+-*/=<>'_^%!?[] (no quotes, backslashes, /* or */)")
    return summary


@dataclass(frozen=True)
class Channel:
    """One feedback channel of the control torque."""

    signal: str  #: position | velocity | acceleration | foot
    delay: int  #: delay as a multiple of the base delay tau (>= 1)

    @property
    def gain(self) -> sp.Symbol:
        return GAIN_SYMBOLS[GAIN_OF_SIGNAL[self.signal]]


@dataclass(frozen=True)
class ModelDescription:
    """A delayed balance model: feedback channels, saturation and default parameters."""

    name: str
    channels: tuple[Channel, ...]
    saturation: str = "tanh"  #: "tanh" (limit alpha) or "none"
    defaults: tuple[tuple[str, float], ...] = field(default=())  #: parameter -> default
    summary: str = ""

    def __post_init__(self) -> None:
        check_name(self.name)
        check_summary(self.name, self.summary)
        if not isinstance(self.channels, tuple) or not self.channels:
            raise DescriptionError(f"model {self.name!r}: no feedback channel")
        seen = set()
        for ch in self.channels:
            if ch.signal not in SIGNALS:
                raise DescriptionError(f"model {self.name!r}: unknown signal {ch.signal!r} "
                                       f"(one of {', '.join(SIGNALS)})")
            if isinstance(ch.delay, bool) or not isinstance(ch.delay, int) or not \
                    1 <= ch.delay <= 6:
                raise DescriptionError(f"model {self.name!r}: delay of {ch.signal} must be an "
                                       f"integer multiple 1..6 of tau, got {ch.delay!r}")
            if ch.signal in seen:
                raise DescriptionError(f"model {self.name!r}: signal {ch.signal} given twice")
            seen.add(ch.signal)
        if self.saturation not in ("tanh", "none"):
            raise DescriptionError(f"model {self.name!r}: saturation must be tanh or none")
        allowed = set(BODY_KEYS) | {GAIN_OF_SIGNAL[c.signal] for c in self.channels}
        for key, value in self.defaults:
            if key not in allowed:
                raise DescriptionError(f"model {self.name!r}: unknown parameter {key!r}")
            if not (isinstance(value, (int, float)) and not isinstance(value, bool)
                    and math.isfinite(value)):
                raise DescriptionError(f"model {self.name!r}: parameter {key} must be a "
                                       f"finite number")

    @property
    def neutral(self) -> bool:
        """Delayed acceleration feedback makes the DDE neutral."""
        return any(c.signal == "acceleration" for c in self.channels)

    @property
    def nonlinearities(self) -> tuple[str, ...]:
        """The nonlinearities of the model's right-hand side: the geometric one (gravity,
        sin phi of (1)) always, the saturation (alpha tanh(u/alpha)) when there is one."""
        return ("geometric",) + (("saturation",) if self.saturation == "tanh" else ())

    @property
    def gains(self) -> tuple[str, ...]:
        return tuple(GAIN_OF_SIGNAL[c.signal] for c in self.channels)

    def delay_of(self, signal: str) -> int | None:
        for c in self.channels:
            if c.signal == signal:
                return c.delay
        return None

    @property
    def max_delay(self) -> int:
        return max(c.delay for c in self.channels)

    def default_values(self) -> dict[str, float]:
        return {k: float(v) for k, v in self.defaults}


def check_acceleration_gain(desc: ModelDescription, accel: float) -> None:
    """Refuse a non-finite gain, and |A| >= 1 for a neutral description: the essential
    spectrum Re lambda -> ln|A| / (n tau) of the neutral equation is then unstable at every
    delay (reference [12] of the paper)."""
    if not math.isfinite(accel):
        raise DescriptionError(f"model {desc.name}: acceleration gain must be finite")
    if desc.neutral and not abs(accel) < 1:
        raise DescriptionError(
            f"model {desc.name}: acceleration gain |A| = {abs(accel):g} >= 1 makes the "
            "essential spectrum of the neutral equation unstable at every delay")


#: what a description file may hold: tables and their keys
TOP_LEVEL_KEYS = ("model", "channels", "parameters")
MODEL_KEYS = ("name", "saturation", "summary")
CHANNEL_KEYS = ("signal", "delay")


def _strict_keys(name: str, table: dict, allowed: tuple[str, ...], where: str) -> None:
    unknown = sorted(set(table) - set(allowed))
    if unknown:
        raise DescriptionError(f"model {name!r}: unknown {where} {', '.join(unknown)} "
                               f"(allowed: {', '.join(allowed)})")


def from_toml_data(data: dict, name: str) -> ModelDescription:
    """A description from parsed TOML, by a strict schema: only the tables [model] (name,
    saturation, summary, all strings), [[channels]] (signal, a string; delay, an integer) and
    [parameters] (numbers), nothing else; ``name`` (the file's stem) names the model unless
    [model] does."""
    _strict_keys(name, data, TOP_LEVEL_KEYS, "top-level key(s) or table(s)")
    model = data.get("model", {})
    if not isinstance(model, dict):
        raise DescriptionError(f"model {name!r}: [model] must be a table")
    _strict_keys(name, model, MODEL_KEYS, "key(s) in [model]")
    for key in MODEL_KEYS:
        if key in model and not isinstance(model[key], str):
            raise DescriptionError(f"model {name!r}: [model] {key} must be a string")
    raw = data.get("channels")
    if not isinstance(raw, list) or not raw:
        raise DescriptionError(f"model {name!r}: needs a [[channels]] list")
    channels = []
    for ch in raw:
        if not isinstance(ch, dict) or set(ch) != set(CHANNEL_KEYS):
            raise DescriptionError(f"model {name!r}: each channel needs exactly signal and "
                                   "delay")
        if not isinstance(ch["signal"], str):
            raise DescriptionError(f"model {name!r}: a channel's signal must be a string")
        channels.append(Channel(ch["signal"], ch["delay"]))
    params = data.get("parameters", {})
    if not isinstance(params, dict):
        raise DescriptionError(f"model {name!r}: [parameters] must be a table")
    return ModelDescription(
        name=model.get("name", name),
        channels=tuple(channels),
        saturation=model.get("saturation", "tanh"),
        defaults=tuple(sorted({**point_m_defaults(channels), **params}.items())),
        summary=model.get("summary", ""),
    )


def point_m_defaults(channels: list[Channel] | tuple[Channel, ...]) -> dict[str, float]:
    """The defaults of a description that names none (or only some) in [parameters]: point
    M's body and gains (Table 1), A = 0 for an acceleration channel; the derivation needs a
    value for each (it tests its factors at points around them)."""
    from derive.parameters import POINT_M

    gains = {GAIN_OF_SIGNAL[c.signal] for c in channels if c.signal in GAIN_OF_SIGNAL}
    out = {k: v for k, v in POINT_M.as_dict().items() if k in BODY_KEYS or k in gains}
    if "A" in gains:
        out["A"] = 0.0
    return out


def from_toml_text(text: str | bytes, name: str) -> ModelDescription:
    """Parse a description (the format of ``derive/models/paper.toml``), within the limits of
    :mod:`derive.toml_input` (size, nesting, key length)."""
    from derive.toml_input import TomlInputError, parse_limited

    data = text.encode("utf-8") if isinstance(text, str) else text
    try:
        parsed = parse_limited(data, f"model {name!r}")
    except TomlInputError as exc:
        raise DescriptionError(str(exc)) from None
    return from_toml_data(parsed, name)


def shipped_models() -> tuple[str, ...]:
    return tuple(sorted(p.stem for p in MODELS_DIR.glob("*.toml")))


@cache
def load(name_or_path: str) -> ModelDescription:
    """A shipped description by name, or a TOML file by path."""
    from derive.toml_input import TomlInputError, read_limited

    path = MODELS_DIR / f"{name_or_path}.toml"
    if not (re.fullmatch(r"[A-Za-z0-9_]+", name_or_path) and path.exists()):
        path = pathlib.Path(name_or_path)
        if not path.suffix == ".toml":
            raise DescriptionError(f"no shipped model {name_or_path!r} (shipped: "
                                   f"{', '.join(shipped_models())}) and not a .toml path")
    try:
        data = read_limited(str(path), "model file")
    except TomlInputError as exc:
        raise DescriptionError(str(exc)) from None
    return from_toml_text(data, path.stem)
