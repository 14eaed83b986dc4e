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
import math
import pathlib
import tomllib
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
        if not self.channels:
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


def from_toml_text(text: str, name: str) -> ModelDescription:
    """Parse a description; the format is that of ``derive/models/paper.toml``."""
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise DescriptionError(f"model {name!r}: malformed TOML: {exc}") from None
    model = data.get("model", {})
    raw = data.get("channels")
    if not isinstance(raw, list) or not raw:
        raise DescriptionError(f"model {name!r}: needs a [[channels]] list")
    channels = []
    for ch in raw:
        if not isinstance(ch, dict) or set(ch) - {"signal", "delay"} or "signal" not in ch \
                or "delay" not in ch:
            raise DescriptionError(f"model {name!r}: each channel needs exactly signal and "
                                   "delay")
        channels.append(Channel(str(ch["signal"]), ch["delay"]))
    params = data.get("parameters", {})
    if not isinstance(params, dict):
        raise DescriptionError(f"model {name!r}: [parameters] must be a table")
    return ModelDescription(
        name=str(model.get("name", name)),
        channels=tuple(channels),
        saturation=str(model.get("saturation", "tanh")),
        defaults=tuple(sorted(params.items())),
        summary=str(model.get("summary", "")),
    )


def shipped_models() -> tuple[str, ...]:
    return tuple(sorted(p.stem for p in MODELS_DIR.glob("*.toml")))


@cache
def load(name_or_path: str) -> ModelDescription:
    """A shipped description by name, or a TOML file by path."""
    path = MODELS_DIR / f"{name_or_path}.toml"
    if not path.exists():
        path = pathlib.Path(name_or_path)
        if not path.suffix == ".toml":
            raise DescriptionError(f"no shipped model {name_or_path!r} (shipped: "
                                   f"{', '.join(shipped_models())}) and not a .toml path")
        if not path.exists():
            raise DescriptionError(f"model file not found: {path}")
    try:
        text = path.read_text()
    except OSError as exc:
        raise DescriptionError(f"cannot read model file {path}: {exc.strerror}") from None
    return from_toml_text(text, path.stem)
