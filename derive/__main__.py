import os
import sys

# One BLAS thread unless the user chose otherwise, set before NumPy loads OpenBLAS: the command
# line's linear algebra is small (sparse LU of ~330 unknowns, 34 x 34 eigenvalue problems),
# where OpenBLAS's thread pool only costs (`python -m derive continue`: 0.84 -> 0.70 s wall on
# this 2-core machine, the same output); worker processes (atlas) inherit it.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

from derive.cli import main  # noqa: E402

sys.exit(main())
