"""The ``c`` backend: a model's generated C library (with the runtime), through ctypes.

:class:`ModelLibrary` is the ctypes view of one library, its layouts read from the generated
``<name>_abi.py``; :class:`CBackend` answers :func:`derive.analysis.analyze` from it (the
crossing walk and the zero-delay count are the runtime's), and gives the batch calls the
charts use.  Compiled on first use (:func:`derive.backends.build.shared_library`).
"""

from __future__ import annotations

import ctypes
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from derive.analysis import Crossing, HopfCoefficients
from derive.backends.build import BuildError, generated_module, shared_library
from derive.models import ModelDescription
from derive.parameters import PhysicalParameters

_CTYPES = {"double": ctypes.c_double, "int": ctypes.c_int}
#: hb_status values the callers treat specially
OK, NO_CROSSING, BUFFER_TOO_SMALL = 0, 5, 6


class StatusError(ArithmeticError):
    """A C function returned a status other than HB_OK (one-line message)."""

    def __init__(self, function: str, status: int, name: str) -> None:
        super().__init__(f"{function}: status {status} ({name})")
        self.function, self.status, self.name = function, status, name


@dataclass(frozen=True)
class Result:
    status: int
    name: str
    values: dict[str, float]

    @property
    def ok(self) -> bool:
        return self.status == OK


class ModelLibrary:
    """ctypes view of one model's generated C library (``<prefix>_*`` functions).

    Parameters are a :class:`PhysicalParameters` or a sequence of the nine values in struct
    order; ``A`` (the acceleration gain) is appended for a model with an acceleration channel
    and ignored otherwise.  Closed forms are called by their name without the prefix, e.g.
    ``lib.call("hopf_coefficients", p, omega_c, tau_c)``.
    """

    def __init__(self, desc: ModelDescription, path: Any) -> None:
        self.abi = generated_module(desc, "_abi")
        self.prefix = self.abi.PREFIX
        self.path = path
        self.lib = ctypes.CDLL(str(path))
        self.fields = tuple(self.abi.PARAMETER_FIELDS)
        self.neutral = "A" in self.fields
        self.Params = type(f"{self.prefix}_params", (ctypes.Structure,),
                           {"_fields_": [(f, ctypes.c_double) for f in self.fields]})
        self.structs = {
            name: type(name, (ctypes.Structure,),
                       {"_fields_": [(f, _CTYPES[t]) for f, t in fields]})
            for name, fields in self.abi.STRUCTS.items()
        }
        pp = ctypes.POINTER(self.Params)
        dp = ctypes.POINTER(ctypes.c_double)
        ip = ctypes.POINTER(ctypes.c_int)
        for name, (uses_p, args, struct, array, outputs) in self.abi.FUNCTIONS.items():
            fn = getattr(self.lib, name)
            argtypes = ([pp] if uses_p else []) + [ctypes.c_double] * len(args)
            if struct:
                argtypes.append(ctypes.POINTER(self.structs[struct]))
            elif array:
                argtypes.append(dp)
            else:
                argtypes += [dp] * len(outputs)
            fn.argtypes, fn.restype = argtypes, ctypes.c_int
        cr = ctypes.POINTER(self.structs["hb_crossing"])
        hr = ctypes.POINTER(self.structs[f"{self.prefix}_hopf_result"])
        sig = {
            "check_parameters": [pp],
            "frequency_roots": [pp, dp, ip],
            "unstable_roots_at_zero_delay": [pp, ip],
            "crossings": [pp, ctypes.c_double, cr, ctypes.c_int, ip],
            "critical_delay": [pp, ctypes.c_double, cr],
            "hopf_point": [pp, ctypes.c_double, hr],
            "unstable_root_count": [pp, ctypes.c_double, ip],
            "unstable_root_count_batch": [pp, dp, ctypes.c_int, ip, ip],
            "hopf_point_batch": [pp, ctypes.c_int, ctypes.c_double, hr, ip],
        }
        for name, argtypes in sig.items():
            fn = self.function(name)
            fn.argtypes, fn.restype = argtypes, ctypes.c_int
        self.lib.hb_status_message.argtypes = [ctypes.c_int]
        self.lib.hb_status_message.restype = ctypes.c_char_p

    def function(self, name: str) -> Any:
        """The ctypes function ``<prefix>_<name>``."""
        return getattr(self.lib, f"{self.prefix}_{name}")

    def params(self, p: PhysicalParameters | Sequence[float], A: float = 0.0
               ) -> ctypes.Structure:
        if isinstance(p, PhysicalParameters):
            values = [p.kt, p.mg, p.l, p.JA, p.kf, p.F, p.P, p.D, p.alpha]
        else:
            values = [float(v) for v in p]
        if len(values) != 9:
            raise TypeError(f"expected 9 parameters, got {len(values)}")
        if self.neutral:
            values.append(float(A))
        return self.Params(*values)

    def params_array(self, rows: np.ndarray, A: float = 0.0) -> Any:
        """An array of n parameter structs from an (n, 9) array (struct order)."""
        arr = np.ascontiguousarray(rows, dtype=np.float64)
        if self.neutral:
            arr = np.ascontiguousarray(np.column_stack([arr, np.full(len(arr), float(A))]))
        if arr.shape[1] != len(self.fields):
            raise TypeError(f"expected rows of {len(self.fields) - self.neutral} parameters")
        return arr, arr.ctypes.data_as(ctypes.POINTER(self.Params))

    def status_name(self, status: int) -> str:
        return self.abi.STATUSES.get(status, ("UNKNOWN", ""))[0]

    def call(self, name: str, p: PhysicalParameters | Sequence[float] | None, *args: float,
             A: float = 0.0) -> Result:
        """Call closed form ``<prefix>_<name>``; outputs by name (empty unless status is OK)."""
        full = f"{self.prefix}_{name}"
        uses_p, arg_names, struct, array, outputs = self.abi.FUNCTIONS[full]
        if len(args) != len(arg_names):
            raise TypeError(f"{full} takes {arg_names}, got {len(args)} values")
        cargs: list = [ctypes.byref(self.params(p, A))] if uses_p else []  # type: ignore[arg-type]
        cargs += [float(a) for a in args]
        fn = getattr(self.lib, full)
        if struct:
            out = self.structs[struct]()
            status = fn(*cargs, ctypes.byref(out))
            values = {o: getattr(out, o) for o in outputs}
        elif array:
            buf = (ctypes.c_double * len(outputs))(*([math.nan] * len(outputs)))
            status = fn(*cargs, buf)
            values = dict(zip(outputs, list(buf), strict=True))
        else:
            cells = [ctypes.c_double(math.nan) for _ in outputs]
            status = fn(*cargs, *[ctypes.byref(c) for c in cells])
            values = {o: c.value for o, c in zip(outputs, cells, strict=True)}
        return Result(status, self.status_name(status), values if status == OK else {})

    def values(self, name: str, p: PhysicalParameters | Sequence[float] | None, *args: float,
               A: float = 0.0) -> list[float]:
        """The outputs of a closed form; :class:`StatusError` unless it succeeds."""
        r = self.call(name, p, *args, A=A)
        if not r.ok:
            raise StatusError(f"{self.prefix}_{name}", r.status, r.name)
        return list(r.values.values())

    def check_parameters(self, p: PhysicalParameters | Sequence[float], A: float = 0.0) -> int:
        return self.function("check_parameters")(ctypes.byref(self.params(p, A)))

    def frequency_roots(self, p: PhysicalParameters | Sequence[float], A: float = 0.0
                        ) -> tuple[int, list[float]]:
        w = (ctypes.c_double * max(1, self.abi.MAX_FREQUENCIES))()
        n = ctypes.c_int(0)
        st = self.function("frequency_roots")(ctypes.byref(self.params(p, A)), w,
                                              ctypes.byref(n))
        return st, list(w[: n.value]) if st == OK else []

    def unstable_roots_at_zero_delay(self, p: PhysicalParameters | Sequence[float],
                                     A: float = 0.0) -> int:
        n = ctypes.c_int(0)
        st = self.function("unstable_roots_at_zero_delay")(ctypes.byref(self.params(p, A)),
                                                           ctypes.byref(n))
        if st != OK:
            raise StatusError(f"{self.prefix}_unstable_roots_at_zero_delay", st,
                              self.status_name(st))
        return n.value

    def crossings(self, p: PhysicalParameters | Sequence[float], tau_max: float,
                  A: float = 0.0, capacity: int = 256) -> tuple[int, list[dict]]:
        """All crossings up to tau_max as dicts of hb_crossing (grows the buffer)."""
        pp = ctypes.byref(self.params(p, A))
        return grown_buffer(self.structs["hb_crossing"], capacity,
                            lambda buf, cap, n: self.function("crossings")(
                                pp, float(tau_max), buf, cap, n))

    def hopf_point(self, p: PhysicalParameters | Sequence[float], tau_max: float,
                   A: float = 0.0) -> tuple[int, dict]:
        """(status, the hopf_result struct as a dict, empty unless status is OK)."""
        st_t = self.structs[f"{self.prefix}_hopf_result"]
        out = st_t()
        st = self.function("hopf_point")(ctypes.byref(self.params(p, A)), float(tau_max),
                                         ctypes.byref(out))
        return st, ({f: getattr(out, f) for f, _ in st_t._fields_} if st == OK else {})

    def unstable_root_count(self, p: PhysicalParameters | Sequence[float], tau: float,
                            A: float = 0.0) -> tuple[int, int]:
        """(status, unstable roots at delay tau)."""
        n = ctypes.c_int(0)
        st = self.function("unstable_root_count")(ctypes.byref(self.params(p, A)),
                                                  float(tau), ctypes.byref(n))
        return st, n.value

    def unstable_root_counts(self, params: np.ndarray, tau: float | np.ndarray,
                             A: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
        """Unstable-root counts for n (parameter set, delay) pairs in one C call: ``params``
        an (n, 9) array in struct order, ``tau`` n delays; (statuses, counts)."""
        arr, pp = self.params_array(params, A)
        n = arr.shape[0]
        taus = np.ascontiguousarray(np.broadcast_to(tau, (n,)), dtype=np.float64)
        count = np.zeros(n, dtype=np.intc)
        status = np.zeros(n, dtype=np.intc)
        ip = ctypes.POINTER(ctypes.c_int)
        self.function("unstable_root_count_batch")(
            pp, taus.ctypes.data_as(ctypes.POINTER(ctypes.c_double)), n,
            count.ctypes.data_as(ip), status.ctypes.data_as(ip))
        return status, count

    def hopf_point_batch(self, params: np.ndarray, tau_max: float, A: float = 0.0
                         ) -> tuple[np.ndarray, np.ndarray]:
        """hopf_point for n parameter sets in one C call: (statuses, a numpy structured array
        with the fields of the hopf_result struct)."""
        arr, pp = self.params_array(params, A)
        n = arr.shape[0]
        res_t = self.structs[f"{self.prefix}_hopf_result"]
        out = (res_t * n)()
        status = (ctypes.c_int * n)()
        self.function("hopf_point_batch")(pp, n, float(tau_max), out, status)
        dtype = np.dtype([(f, np.float64 if t is ctypes.c_double else np.intc)
                          for f, t in res_t._fields_], align=True)
        if dtype.itemsize != ctypes.sizeof(res_t):
            raise TypeError("hopf_result layout differs from its numpy dtype")
        return (np.frombuffer(status, dtype=np.intc).copy(),
                np.frombuffer(out, dtype=dtype).copy())


def grown_buffer(struct: type, capacity: int,
                 call: Callable[[Any, int, Any], int]) -> tuple[int, list[dict]]:
    """Call a C crossing solver ``call(buffer, capacity, &count)``, growing the buffer while it
    reports BUFFER_TOO_SMALL; (status, rows as dicts of the struct)."""
    while True:
        buf = (struct * capacity)()
        n = ctypes.c_int(0)
        st = call(buf, capacity, ctypes.byref(n))
        if st == BUFFER_TOO_SMALL and n.value > capacity:
            capacity = n.value
            continue
        return st, [{f: getattr(buf[i], f) for f, _ in struct._fields_}
                    for i in range(min(n.value, capacity))]


class CBackend:
    """:func:`derive.analysis.analyze` through a model's generated C library."""

    name = "c"

    def __init__(self, model: ModelDescription) -> None:
        self.model = model
        try:
            path = shared_library(model)
        except BuildError as exc:
            raise BuildError("cannot build the C backend: " + str(exc).splitlines()[0]) \
                from exc
        self.lib = ModelLibrary(model, path)

    def derived_parameters(self, p: PhysicalParameters, A: float
                           ) -> tuple[float, float, float, float]:
        a, b, r0, fr = self.lib.values("derived_parameters", p, A=A)
        return a, b, r0, fr

    def unstable_roots_at_zero_delay(self, p: PhysicalParameters, A: float) -> int:
        return self.lib.unstable_roots_at_zero_delay(p, A)

    def crossings(self, p: PhysicalParameters, A: float, tau_max: float) -> list[Crossing]:
        st, rows = self.lib.crossings(p, tau_max, A)
        if st != OK:
            raise StatusError(f"{self.lib.prefix}_crossings", st, self.lib.status_name(st))
        return [Crossing(x["tau"], x["omega"], int(x["direction"]), int(x["branch"]),
                         x["re_dlambda_dtau"]) for x in rows]

    def hopf_coefficients(self, p: PhysicalParameters, A: float, omega_c: float,
                          tau_c: float) -> HopfCoefficients:
        g_re, g_im, d_re, d_im = self.lib.values("hopf_coefficients", p, omega_c, tau_c, A=A)
        gd_re, gd_im, dd_re, dd_im = self.lib.values("hopf_coefficients_direct", p, omega_c,
                                                     tau_c, A=A)
        return HopfCoefficients(complex(g_re, g_im), complex(d_re, d_im),
                                complex(gd_re, gd_im), complex(dd_re, dd_im))

    def delta_split(self, p: PhysicalParameters, A: float, omega_c: float, tau_c: float
                    ) -> tuple[complex, complex]:
        g_re, g_im, s_re, s_im = self.lib.values("delta_split", p, omega_c, tau_c, A=A)
        return complex(g_re, g_im), complex(s_re, s_im)

    def alpha_bautin(self, p: PhysicalParameters, A: float, omega_c: float, tau_c: float
                     ) -> float | None:
        """alpha_B by the generated C (None where it returns NO_SOLUTION)."""
        g, s = self.delta_split(p, A, omega_c, tau_c)
        r = self.lib.call("alpha_bautin", None, g.real, s.real)
        if r.ok:
            return r.values["alpha_B"]
        if r.name == "NO_SOLUTION":
            return None
        raise StatusError(f"{self.lib.prefix}_alpha_bautin", r.status, r.name)
