"""Start-up of the numerics (issue 12, the command line's share of the branch benchmark):
following a branch of a model whose generated code is already rendered in the cache imports
neither SymPy nor Jinja2 (together ~0.3 s of the 1.1 s that `python -m derive continue`
took) nor SciPy's sparse package (~0.24 s with scipy.sparse.linalg: SuperLU's own module is
loaded, derive/numeric/sparse_lu.py).  Two fresh interpreters on the user's cache: the first
may render, the second must not need to."""

from __future__ import annotations

import subprocess
import sys
import textwrap

CHECK = textwrap.dedent("""
    import sys
    import derive.numeric.cli  # the command line's module
    from derive.numeric.continuation import ContinuationOptions, continue_branch
    from derive.numeric.rhs import model_functions
    continue_branch(model_functions("paper"), ContinuationOptions(max_points=3))
    heavy = sorted(n for n in sys.modules if n.split(".")[0] in ("sympy", "jinja2")
                   or n.startswith("scipy.sparse.") and not n.endswith("._superlu")
                   or n == "scipy.sparse")
    print(" ".join(heavy) or "none")
""")


def test_numerics_start_without_sympy_jinja2_or_scipy_sparse():
    runs = [subprocess.run([sys.executable, "-c", CHECK], capture_output=True, text=True,
                           check=True).stdout.split() for _ in range(2)]
    assert runs[1] == ["none"], f"imported on the numerics' path: {' '.join(runs[1][:8])} ..."


BLAS = textwrap.dedent("""
    import os, runpy, sys
    sys.argv = ["derive", "roots", "--tau", "0.1"]
    try:
        runpy.run_module("derive", run_name="__main__")
    except SystemExit:
        pass
    print(os.environ.get("OPENBLAS_NUM_THREADS"))
""")


LATER_SCIPY = textwrap.dedent("""
    import numpy as np
    from derive.numeric.sparse_lu import CSCMatrix, superlu, superlu_module
    mat = CSCMatrix(np.array([4.0, 1.0, 1.0, 3.0]), np.array([0, 1, 0, 1], dtype=np.intc),
                    np.array([0, 2, 4], dtype=np.intc), (2, 2))
    x = superlu(mat, "NATURAL").solve(np.array([1.0, 2.0]))
    import scipy.sparse.linalg as spla
    from scipy.sparse.linalg._dsolve import _superlu
    y = spla.splu(mat.tocsc(), permc_spec="NATURAL", diag_pivot_thresh=0.1).solve(
        np.array([1.0, 2.0]))
    print(_superlu is superlu_module(), bool(np.array_equal(x, y)))
""")


def test_scipy_imported_after_the_loaded_superlu_uses_that_module():
    """SuperLU's module loaded from its file (no scipy.sparse yet) is the one a later import of
    scipy.sparse.linalg uses (one module, not two), and splu through it solves alike."""
    out = subprocess.run([sys.executable, "-c", LATER_SCIPY], capture_output=True, text=True,
                         check=True).stdout.split()
    assert out == ["True", "True"], out


def test_command_line_uses_one_blas_thread_unless_told_otherwise():
    """`python -m derive` sets OPENBLAS_NUM_THREADS=1 before NumPy loads (its linear algebra is
    small: the thread pool only costs), and keeps a value the user set."""
    import os

    env = {k: v for k, v in os.environ.items() if k != "OPENBLAS_NUM_THREADS"}
    unset = subprocess.run([sys.executable, "-c", BLAS], capture_output=True, text=True,
                           check=True, env=env).stdout.split()
    chosen = subprocess.run([sys.executable, "-c", BLAS], capture_output=True, text=True,
                            check=True, env={**env, "OPENBLAS_NUM_THREADS": "2"}).stdout.split()
    assert unset[-1] == "1"
    assert chosen[-1] == "2"
