"""Sparse LU of the collocation systems: SciPy's SuperLU, reached without importing SciPy's
sparse package.

The continuation factorises a bordered Jacobian and a Floquet variational system at every
point (:mod:`derive.numeric.continuation`, :func:`derive.numeric.collocation.floquet_multipliers`)
and needs nothing of ``scipy.sparse`` but SuperLU.  Importing ``scipy.sparse`` costs ~0.19 s
(SciPy 1.17's array-API layer clones NumPy's namespace on import, which imports numpy.f2py,
numpy.testing, ...) and ``scipy.sparse.linalg`` ~0.05 s more: a third of ``python -m derive
continue`` (issue 12, goal 1).  So the matrices assembled here are :class:`CSCMatrix`, a plain
container of the three CSC arrays, and :func:`superlu` calls SuperLU's extension module
(``scipy.sparse.linalg._dsolve._superlu``, the module splu itself calls) loaded from its file
in the installed SciPy, which imports nothing of SciPy's packages.  Where that file is not
found (another SciPy layout), or the module was imported already, it is the module of the
ordinary import.  SciPy is pinned (constraints.txt); ``tests/numeric/test_collocation.py``
checks the result against :func:`scipy.sparse.linalg.splu` bit for bit, and
``tests/test_startup.py`` that a branch imports no ``scipy.sparse``.
"""

from __future__ import annotations

import functools
import importlib.machinery
import importlib.util
import os
import sys
from dataclasses import dataclass
from types import ModuleType
from typing import Any

import numpy as np

#: SuperLU's extension module, as SciPy names it
SUPERLU_MODULE = "scipy.sparse.linalg._dsolve._superlu"


@dataclass(frozen=True)
class CSCMatrix:
    """A sparse matrix in compressed sparse column form: ``data`` (float64), ``indices`` (row
    of each entry, sorted and unique within a column) and ``indptr`` (column starts), int32,
    as :func:`superlu` takes them; ``shape`` (rows, columns)."""

    data: np.ndarray
    indices: np.ndarray
    indptr: np.ndarray
    shape: tuple[int, int]

    def tocsc(self) -> Any:
        """The same matrix as a ``scipy.sparse.csc_matrix`` (imports scipy.sparse)."""
        import scipy.sparse as sps

        return sps.csc_matrix((self.data, self.indices, self.indptr), shape=self.shape)


@functools.cache
def superlu_module() -> ModuleType:
    """SuperLU's extension module: the imported one if SciPy's sparse package is loaded, else
    loaded from its file in the installed SciPy (registered under its own name, so that a
    later import of scipy.sparse.linalg uses this module), else the ordinary import."""
    if SUPERLU_MODULE in sys.modules:
        return sys.modules[SUPERLU_MODULE]
    spec = importlib.util.find_spec("scipy")  # finds the package without importing it
    if spec is not None and spec.submodule_search_locations:
        folder = os.path.join(next(iter(spec.submodule_search_locations)), "sparse", "linalg",
                              "_dsolve")
        for suffix in importlib.machinery.EXTENSION_SUFFIXES:
            path = os.path.join(folder, "_superlu" + suffix)
            if os.path.isfile(path):
                loaded = importlib.util.spec_from_file_location(SUPERLU_MODULE, path)
                if loaded is None or loaded.loader is None:
                    break
                module = importlib.util.module_from_spec(loaded)
                loaded.loader.exec_module(module)
                if hasattr(module, "gstrf"):
                    sys.modules.setdefault(SUPERLU_MODULE, module)
                    return sys.modules[SUPERLU_MODULE]
                break
    import scipy.sparse.linalg  # noqa: F401  (the ordinary import: SciPy's own layout)

    return sys.modules[SUPERLU_MODULE]


def _csc_array(arg: tuple, shape: tuple[int, int]) -> Any:
    """The constructor SuperLU builds its L and U factors with (only if they are asked for)."""
    import scipy.sparse as sps

    return sps.csc_array(arg, shape=shape)


def superlu(mat: CSCMatrix | Any, permc_spec: str) -> Any:
    """SuperLU of a square CSC matrix in canonical form (sorted, unique int32 indices;
    float64 values) as :func:`scipy.sparse.linalg.splu` with threshold partial pivoting at
    0.1 computes it (the same call of SuperLU with the same options), without splu's
    checks and conversions of its argument (~30 us of the ~150 us of a Floquet system
    here).  The matrices assembled by the collocation are canonical by construction (their
    patterns are sorted and unique).  Any other matrix (a SciPy one with int64 indices, say)
    goes to splu.  A singular matrix raises RuntimeError, as splu does."""
    if not (mat.indices.dtype == mat.indptr.dtype == np.intc and mat.data.dtype == np.float64
            and mat.data.flags.c_contiguous):
        import scipy.sparse.linalg as spla

        return spla.splu(mat.tocsc() if isinstance(mat, CSCMatrix) else mat,
                         permc_spec=permc_spec, diag_pivot_thresh=0.1)
    options = {"DiagPivotThresh": 0.1, "ColPerm": permc_spec, "PanelSize": None,
               "Relax": None}
    if permc_spec == "NATURAL":
        options["SymmetricMode"] = True  # as splu sets it for the natural ordering
    return superlu_module().gstrf(mat.shape[0], mat.data.size, mat.data, mat.indices,
                                  mat.indptr, csc_construct_func=_csc_array, ilu=False,
                                  options=options)


class OrderedLU:
    """The sparse LU (SuperLU, threshold partial pivoting at 0.1; column ordering
    ``permc_spec``) of a square matrix assembled in a permuted order (``order``: the position
    of each original row and column; ``inverse``: the original index at each position),
    solving in the original order."""

    def __init__(self, mat: CSCMatrix | Any, order: np.ndarray, inverse: np.ndarray,
                 permc_spec: str = "NATURAL") -> None:
        self.lu = superlu(mat, permc_spec)
        self._order = order
        self._inverse = inverse

    def solve(self, rhs: np.ndarray) -> np.ndarray:
        return self.lu.solve(rhs.take(self._inverse, axis=0)).take(self._order, axis=0)
