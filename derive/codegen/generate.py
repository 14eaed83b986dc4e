"""Write generated/ from the templates: ``python -m derive derive [--output DIR]``.

:func:`generate` renders every target into a directory (the repository's ``generated/`` by
default) and returns the relative paths written: the paper's library (``c/``, ``casadi/``)
and one folder ``<model>/`` per shipped model description (:mod:`.models`).  Running it
twice gives identical bytes.
"""

from __future__ import annotations

from collections.abc import Sequence
from functools import cache
from pathlib import Path

from derive.codegen import casadi_gen, models
from derive.codegen import functions as FN
from derive.codegen.codegen_util import PARAMETER_FIELDS, c_function_data, struct_fields
from derive.codegen.render import render
from derive.description import ModelDescription

#: the repository's generated/ directory (next to the derive package)
GENERATED_DIR = Path(__file__).resolve().parents[2] / "generated"

#: hard bound on the crossings scanned by the C root solvers
MAX_CROSSINGS = 100000


@cache
def c_context() -> dict:
    """Plain data for templates/c/*: statuses, structs, functions (CSE done, printed)."""
    specs = FN.c_specs()
    structs = [
        {"name": s.output_struct, "doc": s.brief, "fields": struct_fields(s)}
        for s in specs if s.output_struct
    ]
    structs += [
        {"name": name, "doc": doc,
         "fields": [{"type": t, "name": n, "doc": d} for t, n, d in fields]}
        for name, doc, fields in FN.SOLVER_STRUCTS
    ]
    clash = {s["name"] for s in structs} & {s.name for s in specs}
    if clash:
        raise ValueError(f"struct and function names collide: {sorted(clash)}")
    return {
        "statuses": [{"name": n, "value": v, "doc": d} for n, v, d in FN.STATUSES],
        "parameter_fields": [{"name": n, "doc": d} for n, _, d in PARAMETER_FIELDS],
        "parameter_checks": [{"condition": c, "doc": d} for c, d in FN.PARAMETER_CHECKS],
        "structs": structs,
        "functions": [c_function_data(s) for s in specs],
        "max_crossings": MAX_CROSSINGS,
    }


#: output file (relative to generated/) -> template (relative to templates/)
C_TARGETS: dict[str, str] = {
    "c/balance.h": "c/balance.h.jinja",
    "c/balance.c": "c/balance.c.jinja",
    "c/balance_roots.c": "c/balance_roots.c.jinja",
    "c/example_control_loop.c": "c/example_control_loop.c.jinja",
    "c/balance_abi.py": "c/balance_abi.py.jinja",
}


def model_files(descriptions: Sequence[ModelDescription] | None = None) -> dict[str, str]:
    """``<model>/<model>.h`` etc. -> text for model descriptions (default: every shipped
    model of derive/models/), see :mod:`.models`."""
    from derive import description

    if descriptions is None:
        descriptions = [description.load(n) for n in description.shipped_models()]
    out: dict[str, str] = {}
    for desc in descriptions:
        out.update(models.rendered_files(desc))
    return out


def rendered_files() -> dict[str, str]:
    """Relative path -> file text, for every generated file: the paper's library (c/,
    casadi/) and one folder per shipped model description."""
    ctx = c_context()
    out = {path: render(tpl, **ctx) for path, tpl in C_TARGETS.items()}
    out.update(casadi_gen.rendered_files())
    out.update(model_files())
    return out


def write_files(files: dict[str, str], output: Path) -> list[str]:
    """Write ``files`` (relative path -> text) under ``output``, rewriting only changed files;
    return the sorted relative paths."""
    for rel, text in sorted(files.items()):
        path = Path(output) / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        if not path.exists() or path.read_bytes() != text.encode("utf-8"):
            path.write_bytes(text.encode("utf-8"))
    return sorted(files)


def generate(output: Path | None = None) -> list[str]:
    """Write every generated file under ``output`` (default generated/); return the paths."""
    root = Path(output) if output is not None else GENERATED_DIR
    files = rendered_files()
    return write_files(files, root)
