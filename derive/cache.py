"""The one cache folder of the project, and the on-disk cache of derived expressions.

Everything the package keeps between runs lives under :func:`cache_root`
(``$HOPF_BALANCE_CACHE``, else ``$XDG_CACHE_HOME/hopf-balance``, else
``~/.cache/hopf-balance``), never inside the source tree:

* ``derivation/``: the SymPy derivation of each model (about 10 s to 1 min per model), so a
  command does not redo it; keyed by a hash of the derivation's sources and the SymPy version
  (also the audit's costliest stage: the paper's scaled acceleration,
  :mod:`derive.paper.reduction`);
* ``render/``: generated code rendered for a model description (:mod:`derive.codegen`);
* ``c/``: compiled C libraries (:mod:`derive.backends.build`).

``DERIVE_NO_CACHE=1`` bypasses the derivation cache.  A cache entry that cannot be read, is
incomplete (its checksum does not match) or cannot be written is ignored (recomputed).  Entries
are read without evaluating code: :func:`parse_srepr` builds the expressions from an
allow-list of SymPy constructors, so a planted file cannot run anything.
"""

from __future__ import annotations

import ast
import hashlib
import json
import os
import pathlib
import re
import tempfile
from collections.abc import Callable, Iterable, Mapping
from functools import cache
from types import MappingProxyType
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    import sympy as sp

PACKAGE = pathlib.Path(__file__).resolve().parent


def cache_root() -> pathlib.Path:
    if os.environ.get("HOPF_BALANCE_CACHE"):
        return pathlib.Path(os.environ["HOPF_BALANCE_CACHE"])
    base = os.environ.get("XDG_CACHE_HOME") or str(pathlib.Path.home() / ".cache")
    return pathlib.Path(base) / "hopf-balance"


_fallback: list[pathlib.Path] = []


def cache_folder(part: str) -> pathlib.Path:
    """``cache_root() / part``, created; when it cannot be created or written (a read-only
    HOME or cache), a private temporary folder of this process instead (removed at exit), so
    a command still works, only without keeping its builds."""
    folder = cache_root() / part
    try:
        folder.mkdir(parents=True, exist_ok=True)
        fd, probe = tempfile.mkstemp(dir=folder, prefix=".probe-")
        os.close(fd)
        os.unlink(probe)
        return folder
    except OSError:
        pass
    if not _fallback:
        import atexit
        import shutil

        _fallback.append(pathlib.Path(tempfile.mkdtemp(prefix="hopf-balance-cache-")))
        atexit.register(shutil.rmtree, _fallback[0], True)
    folder = _fallback[0] / part
    folder.mkdir(parents=True, exist_ok=True)
    return folder


def stale_work_folders(folder: pathlib.Path) -> None:
    """Remove ``.work-<pid>-*`` folders of ``folder`` left by a process that no longer runs
    (a build or rendering killed mid-way)."""
    import shutil

    try:
        entries = list(folder.glob(".work-*"))
    except OSError:
        return
    for entry in entries:
        parts = entry.name.split("-")
        if len(parts) < 3 or not parts[1].isdigit():
            continue
        pid = int(parts[1])
        if pid == os.getpid():
            continue
        try:
            os.kill(pid, 0)
            continue  # still running
        except ProcessLookupError:
            shutil.rmtree(entry, ignore_errors=True)
        except OSError:
            continue


def work_folder(folder: pathlib.Path) -> pathlib.Path:
    """A new private folder ``.work-<pid>-<random>`` in ``folder`` to build in before one
    rename puts the result in place (:func:`stale_work_folders` removes it if this process is
    killed before it can)."""
    stale_work_folders(folder)
    return pathlib.Path(tempfile.mkdtemp(dir=folder, prefix=f".work-{os.getpid()}-"))


def file_digest(path: pathlib.Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def write_manifest(folder: pathlib.Path, names: Iterable[str]) -> None:
    """``MANIFEST.json`` of ``folder``: the SHA-256 of each named file (relative paths)."""
    body = {n: file_digest(folder / n) for n in sorted(names)}
    (folder / "MANIFEST.json").write_text(json.dumps(body, indent=0, sort_keys=True))


def manifest_holds(folder: pathlib.Path, required: Iterable[str]) -> bool:
    """Does ``folder`` have a manifest naming every ``required`` file, and does every file it
    names have its recorded digest (nothing truncated, emptied or replaced)?"""
    try:
        body = json.loads((folder / "MANIFEST.json").read_text())
        if not isinstance(body, dict) or not set(required) <= set(body):
            return False
        for name, digest in body.items():
            path = (folder / name).resolve()
            if folder.resolve() not in path.parents or file_digest(path) != digest:
                return False
        return True
    except (OSError, ValueError, TypeError):
        return False


def safe_name(name: str) -> str:
    """A file-name part made of [A-Za-z0-9_] only (at most 40 characters)."""
    return re.sub(r"[^A-Za-z0-9_]", "_", name)[:40] or "_"


def files_key(paths: Iterable[pathlib.Path], *extra: str) -> str:
    """A hash of files (names relative to the package, contents) and extra strings."""
    h = hashlib.sha256("\0".join(extra).encode())
    for path in sorted(paths):
        h.update(str(path.relative_to(PACKAGE)).encode())
        h.update(path.read_bytes())
    return h.hexdigest()[:20]


def derivation_sources() -> list[pathlib.Path]:
    """The sources every model's derivation depends on."""
    return [PACKAGE / "symbols.py", *sorted((PACKAGE / "models").glob("*.py"))]


#: the layout of an entry (part of its key)
_FORMAT = "checksummed srepr, 2"
#: the SymPy constructors an entry may use (``sp.srepr`` of the derived expressions)
_CONSTRUCTOR_NAMES = ("Add", "Mul", "Pow", "Integer", "Rational", "Float", "Symbol", "exp", "log",
                      "sin", "cos", "tan", "sinh", "cosh", "tanh", "sqrt", "Abs", "re", "im")
_CONSTANT_NAMES = ("I", "pi", "E", "oo", "zoo", "nan")


@cache
def _names() -> tuple[dict[str, object], dict[str, object]]:
    """(constructors, constants) by name; SymPy is imported on the first cache access only
    (the numerics start without it)."""
    import sympy as sp

    return ({n: getattr(sp, n) for n in _CONSTRUCTOR_NAMES},
            {n: getattr(sp, n) for n in _CONSTANT_NAMES})


def parse_srepr(text: str) -> sp.Basic:
    """The expression of an ``sp.srepr`` string, built from the constructors named in
    :data:`_CONSTRUCTOR_NAMES` only (no ``eval``: anything else raises ValueError)."""
    import sympy as sp

    constructors, constants = _names()

    def build(node: ast.AST) -> object:
        if isinstance(node, ast.Constant) and isinstance(node.value, (str, int, float, bool)):
            return node.value
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
            value = build(node.operand)
            if isinstance(value, (int, float)) and not isinstance(value, bool):
                return -value
        if isinstance(node, ast.Name) and node.id in constants:
            return constants[node.id]
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) \
                and node.func.id in constructors:
            args = [build(a) for a in node.args]
            kwargs = {k.arg: build(k.value) for k in node.keywords if k.arg is not None}
            if len(kwargs) != len(node.keywords):
                raise ValueError("** arguments in a cache entry")
            return constructors[node.func.id](*args, **kwargs)
        raise ValueError(f"not an expression of the cache: {ast.dump(node)[:80]}")

    out = build(ast.parse(text, mode="eval").body)
    if not isinstance(out, sp.Basic):
        raise ValueError("a cache entry is not a SymPy expression")
    return out


def _dump(q: Mapping) -> str:
    import sympy as sp

    body = {name: {"expr": sp.srepr(v.expr), "args": [sp.srepr(a) for a in v.args],
                   "equation": v.equation, "description": v.description}
            for name, v in q.items()}
    text = json.dumps(body, indent=0, sort_keys=True)
    return json.dumps({"sha256": hashlib.sha256(text.encode()).hexdigest(), "quantities": body},
                      indent=0, sort_keys=True)


def _load(text: str, kind: type) -> dict:
    data = json.loads(text)
    body = data["quantities"]
    check = json.dumps(body, indent=0, sort_keys=True)
    if hashlib.sha256(check.encode()).hexdigest() != data["sha256"] or not body:
        raise ValueError("incomplete cache entry")
    return {
        name: kind(parse_srepr(v["expr"]), tuple(parse_srepr(a) for a in v["args"]),
                   str(v["equation"]), str(v["description"]))
        for name, v in body.items()
    }


def cached(name: str, build: Callable[[], Mapping], sources: Iterable[pathlib.Path],
           kind: type) -> Mapping:
    """Quantities (``kind``: a NamedTuple expr, args, equation, description) built by
    ``build``, kept under ``derivation/<name>-<key>.json``, the key a hash of ``sources`` and
    the SymPy version; older entries of the same name are removed on write."""
    if os.environ.get("DERIVE_NO_CACHE") == "1":
        return build()
    import sympy as sp

    key = files_key(sources, sp.__version__, _FORMAT)
    folder = cache_root() / "derivation"
    path = folder / f"{safe_name(name)}-{key}.json"
    try:
        return MappingProxyType(_load(path.read_text(), kind))
    except (OSError, ValueError, KeyError, TypeError, SyntaxError, AttributeError,
            RecursionError, MemoryError):
        pass
    q = build()
    try:
        folder.mkdir(parents=True, exist_ok=True)
        with tempfile.NamedTemporaryFile("w", dir=folder, delete=False, suffix=".tmp") as fh:
            fh.write(_dump(q))
        os.replace(fh.name, path)
        for old in folder.glob(f"{safe_name(name)}-*.json"):  # entries of older sources
            if old != path and len(old.stem) == len(path.stem):
                old.unlink(missing_ok=True)
    except OSError:
        pass
    return q


_model_quantities: dict = {}
_derived_here: set = set()


def model_quantities(desc) -> Mapping:  # noqa: ANN001 - a ModelDescription
    """:func:`derive.models.derivation.quantities` of a description, from the derivation cache
    when it is current (key: the description itself, stable across processes, and the
    derivation's sources); one computation per process."""
    if desc not in _model_quantities:
        from derive.models.derivation import Quantity, quantities

        def build() -> dict:
            _derived_here.add(desc)
            return quantities(desc)

        key = hashlib.sha256(repr(desc).encode()).hexdigest()[:16]
        _model_quantities[desc] = cached(f"model-{safe_name(desc.name)}-{key}", build,
                                         derivation_sources(), Quantity)
    return _model_quantities[desc]


def use_model_quantities(desc, quantities: Mapping) -> None:  # noqa: ANN001
    """Let :func:`model_quantities` of ``desc`` return ``quantities`` in this process: a
    derivation done in another process (the workers of ``python -m derive derive``)."""
    _model_quantities[desc] = MappingProxyType(dict(quantities))


def derived_in_this_process(desc) -> bool:  # noqa: ANN001 - a ModelDescription
    """Whether :func:`model_quantities` derived ``desc`` here (False: read from the cache, or
    not asked for yet)."""
    return desc in _derived_here


_fifth_order: dict = {}


def fifth_order_quantities(desc) -> Mapping:  # noqa: ANN001 - a ModelDescription
    """:func:`derive.models.derivation.fifth_order_quantities` of a description (the normal
    form to fifth order, on demand: not part of ``python -m derive derive``), from the
    derivation cache when it is current; its right-hand side is that of
    :func:`model_quantities`."""
    if desc not in _fifth_order:
        from derive.models.derivation import Quantity, fifth_order_quantities

        def build() -> dict:
            rhs = model_quantities(desc)["scaled_rhs"]
            return fifth_order_quantities(desc, rhs.expr, rhs.args[:-1])

        key = hashlib.sha256(repr(desc).encode()).hexdigest()[:16]
        _fifth_order[desc] = cached(f"fifth-{safe_name(desc.name)}-{key}", build,
                                    derivation_sources(), Quantity)
    return _fifth_order[desc]
