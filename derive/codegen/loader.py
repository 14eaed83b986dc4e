"""Compile the generated C on first use and call it through ctypes.

The shared library is built from ``generated/c/*.c`` into a cache directory outside the source
tree (``$DERIVE_CODEGEN_CACHE``, else ``$XDG_CACHE_HOME/derive-codegen``, else
``~/.cache/derive-codegen``), in a subdirectory named by a hash of the sources and the flags,
so a stale build is never loaded.  The ABI (struct layouts, signatures) is read from the
generated ``balance_abi.py``, so loading needs no SymPy work.
"""

from __future__ import annotations

import ctypes
import hashlib
import math
import os
import shutil
import subprocess
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cache
from pathlib import Path
from types import ModuleType

from derive.parameters import PhysicalParameters

#: generated/c of the repository this package runs from
C_DIR = Path(__file__).resolve().parents[2] / "generated" / "c"
#: the C sources of the library (the example program is separate)
LIBRARY_SOURCES = ("balance.c", "balance_roots.c")
#: the warning flags every build uses (issue 3)
STRICT_FLAGS = ("-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-O2")
SANITIZE_FLAGS = ("-fsanitize=address,undefined", "-fno-omit-frame-pointer",
                  "-fno-sanitize-recover=all")


class BuildError(ValueError):
    """The C compiler failed (the message's first line is the command, then its output)."""


def cache_dir() -> Path:
    """Where compiled libraries are kept (never inside the repository)."""
    env = os.environ.get("DERIVE_CODEGEN_CACHE")
    if env:
        return Path(env)
    xdg = os.environ.get("XDG_CACHE_HOME")
    base = Path(xdg) if xdg else Path.home() / ".cache"
    return base / "derive-codegen"


def compiler() -> str:
    return os.environ.get("CC") or shutil.which("cc") or shutil.which("gcc") or "cc"


def build_shared_library(
    flags: Sequence[str] = STRICT_FLAGS, extra: Sequence[str] = (), source_dir: Path = C_DIR,
    sources: Sequence[str] = LIBRARY_SOURCES, headers: Sequence[str] = ("balance.h",),
    library: str = "libbalance.so",
) -> Path:
    """Compile ``sources`` of ``source_dir`` into the cache (once per content hash of the
    sources, ``headers`` and flags); return the .so path.  The defaults are the paper's
    library; a model's library passes its own folder and file names (:func:`load_model`)."""
    paths = [source_dir / s for s in sources]
    cmd_flags = [*flags, *extra, "-fPIC", "-shared"]
    h = hashlib.sha256()
    for src in [*paths, *(source_dir / n for n in headers)]:
        h.update(src.name.encode())
        h.update(src.read_bytes())
    h.update("\0".join([compiler(), *cmd_flags]).encode())
    out_dir = cache_dir() / h.hexdigest()[:20]
    lib = out_dir / library
    if lib.exists():
        return lib
    out_dir.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=out_dir) as tmp:
        tmp_lib = Path(tmp) / library
        cmd = [compiler(), *cmd_flags, "-I", str(source_dir), *map(str, paths), "-o",
               str(tmp_lib), "-lm"]
        res = subprocess.run(cmd, capture_output=True, text=True, check=False)
        if res.returncode != 0:
            raise BuildError(f"{' '.join(cmd)}\n{res.stdout}{res.stderr}")
        os.replace(tmp_lib, lib)
    return lib


def module_from_path(path: Path, name: str) -> ModuleType:
    """Execute a generated Python file as a module without writing __pycache__ into
    generated/ (which must hold only what the generator writes)."""
    mod = ModuleType(name)
    mod.__file__ = str(path)
    exec(compile(path.read_text("utf-8"), str(path), "exec"), mod.__dict__)  # noqa: S102
    return mod


@cache
def abi(source_dir: Path = C_DIR, filename: str = "balance_abi.py") -> ModuleType:
    """The generated ABI description (generated/c/balance_abi.py, or a model's)."""
    return module_from_path(source_dir / filename, filename.removesuffix(".py"))


_CTYPES = {"double": ctypes.c_double, "int": ctypes.c_int}


class BalanceError(ArithmeticError):
    """A C function returned a status other than BALANCE_OK (one-line message)."""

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
        return self.status == 0


class BalanceLibrary:
    """ctypes view of the generated C library."""

    def __init__(self, path: Path, source_dir: Path = C_DIR) -> None:
        self.path = path
        self.abi = abi(source_dir)
        self.lib = ctypes.CDLL(str(path))
        self.Params = type("balance_params", (ctypes.Structure,),
                           {"_fields_": [(f, ctypes.c_double) for f in self.abi.PARAMETER_FIELDS]})
        self.structs = {
            name: type(name, (ctypes.Structure,),
                       {"_fields_": [(f, _CTYPES[t]) for f, t in fields]})
            for name, fields in self.abi.STRUCTS.items()
        }
        pp = ctypes.POINTER(self.Params)
        for name, (uses_p, args, struct, outputs) in self.abi.FUNCTIONS.items():
            fn = getattr(self.lib, name)
            argtypes = ([pp] if uses_p else []) + [ctypes.c_double] * len(args)
            if struct:
                argtypes.append(ctypes.POINTER(self.structs[struct]))
            else:
                argtypes += [ctypes.POINTER(ctypes.c_double)] * len(outputs)
            fn.argtypes, fn.restype = argtypes, ctypes.c_int
        cr = self.structs["balance_crossing"]
        sig = {
            "balance_check_parameters": [pp],
            "balance_frequency_roots": [pp, ctypes.POINTER(ctypes.c_double),
                                        ctypes.POINTER(ctypes.c_int)],
            "balance_unstable_roots_at_zero_delay": [pp, ctypes.POINTER(ctypes.c_int)],
            "balance_crossings": [pp, ctypes.c_double, ctypes.POINTER(cr), ctypes.c_int,
                                  ctypes.POINTER(ctypes.c_int)],
            "balance_critical_delay": [pp, ctypes.c_double, ctypes.POINTER(cr)],
            "balance_hopf_point": [pp, ctypes.c_double,
                                   ctypes.POINTER(self.structs["balance_hopf_result"])],
        }
        sig["balance_unstable_root_count_batch"] = [
            pp, ctypes.POINTER(ctypes.c_double), ctypes.c_int, ctypes.POINTER(ctypes.c_int),
            ctypes.POINTER(ctypes.c_int)]
        sig["balance_hopf_point_batch"] = [
            pp, ctypes.c_int, ctypes.c_double,
            ctypes.POINTER(self.structs["balance_hopf_result"]), ctypes.POINTER(ctypes.c_int)]
        for name, argtypes in sig.items():
            fn = getattr(self.lib, name)
            fn.argtypes, fn.restype = argtypes, ctypes.c_int
        self.lib.balance_status_message.argtypes = [ctypes.c_int]
        self.lib.balance_status_message.restype = ctypes.c_char_p

    # --- helpers ---------------------------------------------------------------------------
    def params(self, p: PhysicalParameters | Sequence[float]) -> ctypes.Structure:
        if isinstance(p, PhysicalParameters):
            values = (p.kt, p.mg, p.l, p.JA, p.kf, p.F, p.P, p.D, p.alpha)
        else:
            values = tuple(float(v) for v in p)
        return self.Params(*values)

    def status_name(self, status: int) -> str:
        return self.abi.STATUSES.get(status, ("UNKNOWN", ""))[0]

    def call(self, name: str, p: PhysicalParameters | Sequence[float] | None,
             *args: float) -> Result:
        """Call a closed-form function; outputs by name (empty unless status is OK)."""
        uses_p, arg_names, struct, outputs = self.abi.FUNCTIONS[name]
        if len(args) != len(arg_names):
            raise TypeError(f"{name} takes {arg_names}, got {len(args)} values")
        cargs: list = []
        if uses_p:
            cargs.append(ctypes.byref(self.params(p)))  # type: ignore[arg-type]
        cargs += [float(a) for a in args]
        if struct:
            out = self.structs[struct]()
            status = getattr(self.lib, name)(*cargs, ctypes.byref(out))
            values = {o: getattr(out, o) for o in outputs}
        else:
            cells = [ctypes.c_double(math.nan) for _ in outputs]
            status = getattr(self.lib, name)(*cargs, *[ctypes.byref(c) for c in cells])
            values = {o: c.value for o, c in zip(outputs, cells, strict=True)}
        return Result(status, self.status_name(status), values if status == 0 else {})

    def check_parameters(self, p: PhysicalParameters | Sequence[float]) -> int:
        return self.lib.balance_check_parameters(ctypes.byref(self.params(p)))

    def frequency_roots(self, p: PhysicalParameters | Sequence[float]) -> tuple[int, list[float]]:
        w = (ctypes.c_double * 4)()
        n = ctypes.c_int(0)
        st = self.lib.balance_frequency_roots(ctypes.byref(self.params(p)), w, ctypes.byref(n))
        return st, list(w[: n.value]) if st == 0 else []

    def unstable_roots_at_zero_delay(self, p: PhysicalParameters | Sequence[float]) -> int:
        n = ctypes.c_int(0)
        st = self.lib.balance_unstable_roots_at_zero_delay(ctypes.byref(self.params(p)),
                                                           ctypes.byref(n))
        if st != 0:
            raise BalanceError("balance_unstable_roots_at_zero_delay", st, self.status_name(st))
        return n.value

    def crossings(self, p: PhysicalParameters | Sequence[float], tau_max: float,
                  capacity: int = 256) -> tuple[int, list[dict]]:
        """All crossings up to tau_max (grows the buffer as needed)."""
        pp = ctypes.byref(self.params(p))
        return _grown_crossings(self.structs["balance_crossing"], capacity,
                                lambda buf, cap, n: self.lib.balance_crossings(
                                    pp, float(tau_max), buf, cap, n))

    def hopf_point(self, p: PhysicalParameters | Sequence[float],
                   tau_max: float) -> tuple[int, dict]:
        st_t = self.structs["balance_hopf_result"]
        out = st_t()
        st = self.lib.balance_hopf_point(ctypes.byref(self.params(p)), float(tau_max),
                                         ctypes.byref(out))
        return st, ({f: getattr(out, f) for f, _ in st_t._fields_} if st == 0 else {})


    def hopf_point_batch(self, params: Sequence[Sequence[float]], tau_max: float):
        """balance_hopf_point for many points in one C call: (statuses, results array).

        ``params`` is an (n, 9) array-like in struct order; results come back as a numpy
        structured array with the fields of balance_hopf_result.
        """
        import numpy as np

        arr = np.ascontiguousarray(params, dtype=np.float64)
        n = arr.shape[0]
        res_t = self.structs["balance_hopf_result"]
        out = (res_t * n)()
        status = (ctypes.c_int * n)()
        self.lib.balance_hopf_point_batch(
            arr.ctypes.data_as(ctypes.POINTER(self.Params)), n, float(tau_max), out, status)
        dtype = np.dtype([(f, np.float64 if t is ctypes.c_double else np.intc)
                          for f, t in res_t._fields_], align=True)
        if dtype.itemsize != ctypes.sizeof(res_t):
            raise TypeError("balance_hopf_result layout differs from its numpy dtype")
        return (np.frombuffer(status, dtype=np.intc).copy(),
                np.frombuffer(out, dtype=dtype).copy())

    def unstable_root_counts(self, params, tau):
        """Unstable-root counts for n (parameter set, delay) pairs in one C call.

        ``params`` is an (n, 9) array-like in struct order, ``tau`` n delays; returns
        (statuses, counts) as numpy arrays.
        """
        import numpy as np

        arr = np.ascontiguousarray(params, dtype=np.float64)
        taus = np.ascontiguousarray(np.broadcast_to(tau, (arr.shape[0],)), dtype=np.float64)
        n = arr.shape[0]
        count = np.zeros(n, dtype=np.intc)
        status = np.zeros(n, dtype=np.intc)
        ip = ctypes.POINTER(ctypes.c_int)
        self.lib.balance_unstable_root_count_batch(
            arr.ctypes.data_as(ctypes.POINTER(self.Params)),
            taus.ctypes.data_as(ctypes.POINTER(ctypes.c_double)), n,
            count.ctypes.data_as(ip), status.ctypes.data_as(ip))
        return status, count


@cache
def load(sanitize: bool = False) -> BalanceLibrary:
    """Build (if needed) and load the generated library; cached per process."""
    if sanitize:
        raise ValueError("sanitizer builds cannot be loaded into Python; run them as programs")
    return BalanceLibrary(build_shared_library())


# --- per-model libraries (generated/<model>/, derive.codegen.models) ---------------------------
#: the repository's generated/ directory
GENERATED_DIR = C_DIR.parent


def model_files(prefix: str) -> tuple[tuple[str, ...], tuple[str, ...], str, str]:
    """(C sources, headers, shared-library name, ABI file) of a model's generated folder."""
    return ((f"{prefix}.c", f"{prefix}_roots.c"), (f"{prefix}.h",), f"lib{prefix}.so",
            f"{prefix}_abi.py")


def model_source_dir(desc: object) -> Path:
    """The folder with a model's generated files: ``generated/<name>/`` for a shipped model
    (the golden test keeps it current), else rendered on first use into the cache
    (``<cache>/models/<hash of the description>/<name>/``, needs the SymPy derivation)."""
    from derive import description
    from derive.codegen.models import c_prefix

    prefix = c_prefix(desc)  # type: ignore[arg-type]
    if prefix in description.shipped_models() and description.load(prefix) == desc \
            and (GENERATED_DIR / prefix / f"{prefix}.h").exists():
        return GENERATED_DIR / prefix
    key = hashlib.sha256(repr(desc).encode()).hexdigest()[:20]
    root = cache_dir() / "models" / key
    if not (root / prefix / f"{prefix}_casadi.py").exists():
        from derive.codegen.generate import model_files as render_models
        from derive.codegen.generate import write_files

        root.mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryDirectory(dir=root) as tmp:
            write_files(render_models([desc]), Path(tmp))  # type: ignore[list-item]
            if not (root / prefix).exists():
                os.replace(Path(tmp) / prefix, root / prefix)
    return root / prefix


def _grown_crossings(struct: type, capacity: int, call) -> tuple[int, list[dict]]:  # noqa: ANN001
    """Call a C crossing solver ``call(buffer, capacity, &count)``, growing the buffer while it
    reports BUFFER_TOO_SMALL; (status, rows as dicts of the crossing struct)."""
    while True:
        buf = (struct * capacity)()
        n = ctypes.c_int(0)
        st = call(buf, capacity, ctypes.byref(n))
        if st == 6 and n.value > capacity:  # BUFFER_TOO_SMALL
            capacity = n.value
            continue
        return st, [{f: getattr(buf[i], f) for f, _ in struct._fields_}
                    for i in range(min(n.value, capacity))]


class ModelLibrary:
    """ctypes view of one model's generated C library (``<prefix>_*`` functions).

    Parameters are a :class:`PhysicalParameters` or a sequence of the nine values in struct
    order; ``A`` (the acceleration gain) is appended for a model with an acceleration channel
    and ignored otherwise.  Closed forms are called by their name without the prefix, e.g.
    ``lib.call("hopf_coefficients", p, omega_c, tau_c)``.
    """

    def __init__(self, path: Path, source_dir: Path, prefix: str) -> None:
        self.path, self.prefix = path, prefix
        self.abi = abi(source_dir, model_files(prefix)[3])
        self.lib = ctypes.CDLL(str(path))
        self.fields = tuple(self.abi.PARAMETER_FIELDS)
        self.neutral = "A" in self.fields
        self.Params = type(f"{prefix}_params", (ctypes.Structure,),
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
        cr = ctypes.POINTER(self.structs[f"{prefix}_crossing"])
        sig = {
            "check_parameters": [pp],
            "frequency_roots": [pp, dp, ip],
            "unstable_roots_at_zero_delay": [pp, ip],
            "crossings": [pp, ctypes.c_double, cr, ctypes.c_int, ip],
            "critical_delay": [pp, ctypes.c_double, cr],
            "hopf_point": [pp, ctypes.c_double,
                           ctypes.POINTER(self.structs[f"{prefix}_hopf_result"])],
        }
        for name, argtypes in sig.items():
            fn = self._fn(name)
            fn.argtypes, fn.restype = argtypes, ctypes.c_int
        self._fn("status_message").argtypes = [ctypes.c_int]
        self._fn("status_message").restype = ctypes.c_char_p

    def _fn(self, name: str):  # noqa: ANN202 -- a ctypes function pointer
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
        return Result(status, self.status_name(status), values if status == 0 else {})

    def check_parameters(self, p: PhysicalParameters | Sequence[float], A: float = 0.0) -> int:
        return self._fn("check_parameters")(ctypes.byref(self.params(p, A)))

    def frequency_roots(self, p: PhysicalParameters | Sequence[float], A: float = 0.0
                        ) -> tuple[int, list[float]]:
        w = (ctypes.c_double * max(1, self.abi.MAX_FREQUENCIES))()
        n = ctypes.c_int(0)
        st = self._fn("frequency_roots")(ctypes.byref(self.params(p, A)), w, ctypes.byref(n))
        return st, list(w[: n.value]) if st == 0 else []

    def unstable_roots_at_zero_delay(self, p: PhysicalParameters | Sequence[float],
                                     A: float = 0.0) -> int:
        n = ctypes.c_int(0)
        st = self._fn("unstable_roots_at_zero_delay")(ctypes.byref(self.params(p, A)),
                                                      ctypes.byref(n))
        if st != 0:
            raise BalanceError(f"{self.prefix}_unstable_roots_at_zero_delay", st,
                               self.status_name(st))
        return n.value

    def crossings(self, p: PhysicalParameters | Sequence[float], tau_max: float,
                  A: float = 0.0, capacity: int = 256) -> tuple[int, list[dict]]:
        """All crossings up to tau_max as dicts of the crossing struct (grows the buffer)."""
        pp = ctypes.byref(self.params(p, A))
        return _grown_crossings(self.structs[f"{self.prefix}_crossing"], capacity,
                                lambda buf, cap, n: self._fn("crossings")(
                                    pp, float(tau_max), buf, cap, n))

    def hopf_point(self, p: PhysicalParameters | Sequence[float], tau_max: float,
                   A: float = 0.0) -> tuple[int, dict]:
        """(status, the hopf_result struct as a dict, empty unless status is OK)."""
        st_t = self.structs[f"{self.prefix}_hopf_result"]
        out = st_t()
        st = self._fn("hopf_point")(ctypes.byref(self.params(p, A)), float(tau_max),
                                    ctypes.byref(out))
        return st, ({f: getattr(out, f) for f, _ in st_t._fields_} if st == 0 else {})

    def scaled_rhs(self, p: PhysicalParameters | Sequence[float], A: float,
                   *states_and_tau: float) -> float:
        """d^2phi/dT^2 of the full model (states in abi.STATES order, then tau)."""
        r = self.call("scaled_rhs", p, *states_and_tau, A=A)
        if not r.ok:
            raise BalanceError(f"{self.prefix}_scaled_rhs", r.status, r.name)
        return r.values["x_ddot"]


@cache
def load_model(desc: object, flags: tuple[str, ...] = STRICT_FLAGS) -> ModelLibrary:
    """Build (if needed) and load the C library of a model description; cached per process."""
    source_dir = model_source_dir(desc)
    prefix = source_dir.name
    sources, headers, library, _ = model_files(prefix)
    path = build_shared_library(flags, source_dir=source_dir, sources=sources,
                                headers=headers, library=library)
    return ModelLibrary(path, source_dir, prefix)
