"""Code generation: a model's derivation -> Jinja templates -> C99 and CasADi.

Layout (after SymForce): :mod:`.c_printer` and :mod:`.casadi_printer` print expressions,
:mod:`.specs` does the CSE and line wrapping and turns a function specification into plain
data, :mod:`.functions` says which derived quantity of a model becomes which generated
function, :mod:`.render` holds the single Jinja environment (templates are package data) and
:mod:`.generate` writes one folder per model and copies the hand-written C runtime
(``runtime/``).  :mod:`.cli` wires the ``derive`` subcommand.  Building and loading the
generated code is :mod:`derive.backends`'.  See README.md in this folder.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from derive.models import ModelDescription


def c_prefix(desc: ModelDescription) -> str:
    """The C prefix (and folder name) of a model: its name, checked in one place
    (:func:`derive.models.description.check_name`: a C identifier that is no C keyword and no
    C or POSIX header name).  Here, not in :mod:`.functions`, so that finding a rendered model
    (the backends' start-up) needs no SymPy."""
    from derive.models.description import check_name

    return check_name(desc.name)
