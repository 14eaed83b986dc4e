"""``python -m derive.codegen derive [--output DIR] [--check]``."""

import sys

from derive.codegen.cli import main

sys.exit(main())
