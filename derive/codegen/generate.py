"""Write generated code: one folder per model description, and the runtime.

:func:`model_files` renders one model's folder (``<name>/<name>.h``, ``.c``, the float
library ``_float.h``, ``_float.c``, the control fast path ``_control[_float].h``, ``.c``,
``_abi.py``, ``_casadi.py``); :func:`runtime_files` is the hand-written runtime
(``runtime/hb_runtime.h``, ``hb_runtime_api.h``, ``.c``, the delay line ``hb_delay.c``,
package data of
:mod:`derive.codegen`) copied as it is; :func:`generate` writes every
shipped model and the runtime (``python -m derive derive``: generated/).  The same bytes every
time.  :func:`model_folder` keeps a rendered model (any description, shipped or not) in the
cache folder, for the backends to load.
"""

from __future__ import annotations

import hashlib
import importlib.metadata
import importlib.resources
import os
import shutil
from collections.abc import Sequence
from functools import cache
from pathlib import Path

from derive.cache import (
    PACKAGE,
    cache_folder,
    files_key,
    manifest_holds,
    safe_name,
    work_folder,
    write_manifest,
)
from derive.codegen.functions import (
    TARGETS,
    c_context,
    c_prefix,
    casadi_context,
    control_context,
)
from derive.codegen.render import TEMPLATE_DIR, render
from derive.models import ModelDescription, load, shipped_models

#: the hand-written C runtime (package data)
RUNTIME_DIR = Path(str(importlib.resources.files("derive.codegen") / "runtime"))
RUNTIME_FILES = ("hb_runtime.h", "hb_runtime_api.h", "hb_runtime.c", "hb_delay.c")
#: the folder ``python -m derive derive`` writes by default (relative to the working directory)
DEFAULT_OUTPUT = Path("generated")


def runtime_files() -> dict[str, str]:
    """``runtime/<file>`` -> text of the hand-written runtime."""
    return {f"runtime/{n}": (RUNTIME_DIR / n).read_text("utf-8") for n in RUNTIME_FILES}


@cache
def model_files(desc: ModelDescription) -> dict[str, str]:
    """``<prefix>/<prefix><suffix>`` -> text, for every file of one model."""
    prefix = c_prefix(desc)
    out = {}
    for suffix, template, precision in TARGETS:
        if precision is None:
            context = casadi_context(desc)
        elif precision.startswith("control-"):
            context = control_context(desc, precision.removeprefix("control-"))
        else:
            context = c_context(desc, precision)
        out[f"{prefix}/{prefix}{suffix}"] = render(template, **context)
    return out


def rendered_files(descriptions: Sequence[ModelDescription] | None = None) -> dict[str, str]:
    """Relative path -> text of every generated file: one folder per description (default:
    every shipped one) and the runtime."""
    if descriptions is None:
        descriptions = [load(n) for n in shipped_models()]
    out = runtime_files()
    for desc in descriptions:
        out.update(model_files(desc))
    return out


def write_files(files: dict[str, str], output: Path) -> list[str]:
    """Write ``files`` (relative path -> text) under ``output``, each complete or untouched
    (:func:`derive.output.write_output`: a temporary file renamed into place, the umask's
    mode), rewriting only changed files; return the sorted relative paths."""
    from derive.output import write_output

    for rel, text in sorted(files.items()):
        path = Path(output) / rel
        data = text.encode("utf-8")
        if path.is_file() and path.read_bytes() == data:
            continue
        path.parent.mkdir(parents=True, exist_ok=True)
        write_output(path, data)
    return sorted(files)


def generate(output: Path = DEFAULT_OUTPUT,
             descriptions: Sequence[ModelDescription] | None = None) -> list[str]:
    """Write every generated file under ``output``; return the relative paths."""
    return write_files(rendered_files(descriptions), Path(output))


def generator_key() -> str:
    """A hash of everything rendered code depends on: the derivation, the generator, the
    templates, the runtime and the versions of SymPy and Jinja2."""
    paths = [PACKAGE / "symbols.py", PACKAGE / "cache.py",
             *(PACKAGE / "models").glob("*.py"), *(PACKAGE / "codegen").glob("*.py"),
             *TEMPLATE_DIR.rglob("*.jinja"), *(RUNTIME_DIR / n for n in RUNTIME_FILES)]
    versions = [importlib.metadata.version(d) for d in ("sympy", "jinja2")]
    return files_key(paths, *versions)


def model_folder(desc: ModelDescription) -> Path:
    """A folder holding ``<prefix>/`` (the model's generated files) and ``runtime/``, rendered
    on first use into the cache (``render/<name>-<key>/``, the key a hash of the description
    and :func:`generator_key`); written in a private work folder renamed into place, with a
    manifest of digests: a folder that is incomplete or damaged is rendered again, never
    used."""
    prefix = c_prefix(desc)
    key = hashlib.sha256(f"{desc!r}\0{generator_key()}".encode()).hexdigest()[:20]
    render_dir = cache_folder("render")
    root = render_dir / f"{safe_name(desc.name)}-{key}"
    required = [f"{prefix}/{prefix}_casadi.py"]  # the manifest, written last, names the rest
    if manifest_holds(root, required):
        return root
    files = {**runtime_files(), **model_files(desc)}
    if root.exists():
        shutil.rmtree(root, ignore_errors=True)
    work = work_folder(render_dir)
    try:
        write_files(files, work)
        write_manifest(work, files)
        try:
            os.replace(work, root)
        except OSError:  # another process was quicker: its folder is the same
            if not manifest_holds(root, required):
                raise
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return root
