"""On-disk cache of the derived expressions, so a command-line call does not redo the SymPy
derivation (about 10 s) each time.

The cache file is keyed by a hash of the package's source files and the SymPy version, so any
change of the derivation invalidates it.  It lives outside the source tree:
``$DERIVE_CACHE_DIR``, else ``$XDG_CACHE_HOME/hopf-balance``, else ``~/.cache/hopf-balance``.
``DERIVE_NO_CACHE=1`` bypasses it.  A cache that cannot be read or written is ignored.
"""

from __future__ import annotations

import hashlib
import json
import os
import pathlib
import tempfile
from collections.abc import Callable, Mapping
from functools import cache
from types import MappingProxyType

import sympy as sp

from derive.expressions import Quantity, quantities

_PACKAGE = pathlib.Path(__file__).resolve().parent


def cache_dir() -> pathlib.Path:
    if os.environ.get("DERIVE_CACHE_DIR"):
        return pathlib.Path(os.environ["DERIVE_CACHE_DIR"])
    base = os.environ.get("XDG_CACHE_HOME") or str(pathlib.Path.home() / ".cache")
    return pathlib.Path(base) / "hopf-balance"


def source_key() -> str:
    h = hashlib.sha256(sp.__version__.encode())
    for path in sorted(_PACKAGE.glob("*.py")):
        h.update(path.name.encode())
        h.update(path.read_bytes())
    return h.hexdigest()[:20]


def _dump(q: Mapping[str, Quantity]) -> str:
    return json.dumps({
        name: {"expr": sp.srepr(v.expr), "args": [sp.srepr(a) for a in v.args],
               "equation": v.equation, "description": v.description}
        for name, v in q.items()
    }, indent=0, sort_keys=True)


def _load(text: str) -> dict[str, Quantity]:
    data = json.loads(text)
    return {
        name: Quantity(sp.sympify(v["expr"]), tuple(sp.sympify(a) for a in v["args"]),
                       v["equation"], v["description"])
        for name, v in data.items()
    }


@cache
def cached_quantities() -> Mapping[str, Quantity]:
    """:func:`derive.expressions.quantities`, from the disk cache when it is current."""
    return cached("quantities", quantities)


def cached(name: str, build: Callable[[], Mapping[str, Quantity]]) -> Mapping[str, Quantity]:
    """Quantities built by ``build``, kept on disk under ``name`` (keyed by the sources)."""
    if os.environ.get("DERIVE_NO_CACHE") == "1":
        return build()
    path = cache_dir() / f"{name}-{source_key()}.json"
    try:
        return MappingProxyType(_load(path.read_text()))
    except (OSError, ValueError, KeyError, TypeError, SyntaxError, sp.SympifyError):
        pass
    q = build()
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        with tempfile.NamedTemporaryFile("w", dir=path.parent, delete=False,
                                         suffix=".tmp") as fh:
            fh.write(_dump(q))
        os.replace(fh.name, path)
        for old in path.parent.glob(f"{name}-*.json"):  # entries of older sources
            if old != path and len(old.stem) == len(path.stem):
                old.unlink(missing_ok=True)
    except OSError:
        pass
    return q
