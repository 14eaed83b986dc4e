"""Building and loading a model's generated code: the one place that does it.

A model's generated folder comes from :func:`derive.codegen.generate.model_folder` (rendered
into the cache on first use, for any description); this module compiles its C with the
runtime into a shared library in the cache (``c/<hash>/lib<name>.so``, the hash of the
sources, the compiler and the flags, so a stale build is never loaded) and executes its
generated Python (the ABI, the CasADi builders) without writing ``__pycache__``.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
from collections.abc import Sequence
from pathlib import Path
from types import ModuleType

from derive.cache import cache_folder, manifest_holds, work_folder, write_manifest
from derive.models import ModelDescription

#: the warning flags every build uses
STRICT_FLAGS = ("-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-O2")
#: added for the float library: the runtime compiled for float (hbf_*), and no double
#: operation anywhere (a promotion to double is an error)
FLOAT_FLAGS = ("-DHB_FLOAT=1", "-Wdouble-promotion")
#: the precisions of a model's C library (derive.codegen.c_printer.PRECISIONS)
PRECISIONS = ("double", "float")
SANITIZE_FLAGS = ("-fsanitize=address,undefined,float-cast-overflow", "-fno-omit-frame-pointer",
                  "-fno-sanitize-recover=all")


class BuildError(ValueError):
    """The C compiler failed or is missing (the first line says which command)."""


def compiler() -> str:
    return os.environ.get("CC") or shutil.which("cc") or shutil.which("gcc") or "cc"


def model_folder(desc: ModelDescription) -> Path:
    """The folder with ``<name>/`` and ``runtime/`` of a description (rendered if needed)."""
    from derive.codegen.generate import model_folder as rendered

    return rendered(desc)


def sources(folder: Path, prefix: str, precision: str = "double"
            ) -> tuple[list[Path], list[Path]]:
    """(C sources, include folders) of a model's library in a generated folder: ``<name>.c``
    (double) or ``<name>_float.c`` (float; the runtime source is the same, compiled with
    :data:`FLOAT_FLAGS`)."""
    name = prefix if precision == "double" else f"{prefix}_float"
    return ([folder / prefix / f"{name}.c", folder / "runtime" / "hb_runtime.c"],
            [folder / prefix, folder / "runtime"])


def shared_library(desc: ModelDescription, flags: Sequence[str] = STRICT_FLAGS,
                   precision: str = "double") -> Path:
    """Compile a model's C library in ``precision`` ("double" or "float", the latter with
    :data:`FLOAT_FLAGS` added; once per content hash of its sources and headers, the
    compiler and the flags) into the cache; return the .so path."""
    from derive.codegen.functions import c_prefix

    if precision not in PRECISIONS:
        raise ValueError(f"unknown precision {precision!r} (one of {', '.join(PRECISIONS)})")
    prefix = c_prefix(desc)
    folder = model_folder(desc)
    srcs, includes = sources(folder, prefix, precision)
    extra = FLOAT_FLAGS if precision == "float" else ()
    cmd_flags = [*flags, *extra, "-fPIC", "-shared"]
    h = hashlib.sha256("\0".join([compiler(), *cmd_flags]).encode())
    for path in [*srcs, *(d / f for d in includes for f in sorted(os.listdir(d))
                          if f.endswith(".h"))]:
        h.update(path.name.encode())
        h.update(path.read_bytes())
    c_dir = cache_folder("c")
    out_dir = c_dir / h.hexdigest()[:20]
    lib = out_dir / f"lib{srcs[0].stem}.so"
    if manifest_holds(out_dir, [lib.name]):
        return lib
    if out_dir.exists():  # incomplete or damaged (emptied, truncated): never loaded
        shutil.rmtree(out_dir, ignore_errors=True)
    if shutil.which(compiler()) is None:
        raise BuildError(f"no C compiler {compiler()!r} found (install gcc, or set CC)")
    work = work_folder(c_dir)
    try:
        tmp_lib = work / lib.name
        cmd = [compiler(), *cmd_flags, *(f"-I{d}" for d in includes), *map(str, srcs), "-o",
               str(tmp_lib), "-lm"]
        res = subprocess.run(cmd, capture_output=True, text=True, check=False)
        if res.returncode != 0:
            raise BuildError(f"{' '.join(cmd)}\n{res.stdout}{res.stderr}")
        write_manifest(work, [lib.name])
        try:
            os.replace(work, out_dir)
        except OSError:  # another process was quicker: its build is the same
            if not manifest_holds(out_dir, [lib.name]):
                raise
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return lib


def module_from_path(path: Path, name: str) -> ModuleType:
    """Execute a generated Python file as a module without writing __pycache__ next to it."""
    mod = ModuleType(name)
    mod.__file__ = str(path)
    exec(compile(path.read_text("utf-8"), str(path), "exec"), mod.__dict__)  # noqa: S102
    return mod


def generated_module(desc: ModelDescription, suffix: str) -> ModuleType:
    """A model's generated Python module ``<name><suffix>.py`` (``_abi`` or ``_casadi``)."""
    from derive.codegen.functions import c_prefix

    prefix = c_prefix(desc)
    return module_from_path(model_folder(desc) / prefix / f"{prefix}{suffix}.py",
                            f"{prefix}{suffix}")
