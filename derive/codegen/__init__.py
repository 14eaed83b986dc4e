"""Code generation: a model's derivation -> Jinja templates -> C99 and CasADi.

Layout (after SymForce): :mod:`.c_printer` and :mod:`.casadi_printer` print expressions,
:mod:`.specs` does the CSE and line wrapping and turns a function specification into plain
data, :mod:`.functions` says which derived quantity of a model becomes which generated
function, :mod:`.render` holds the single Jinja environment (templates are package data) and
:mod:`.generate` writes one folder per model and copies the hand-written C runtime
(``runtime/``).  :mod:`.cli` wires the ``derive`` subcommand.  Building and loading the
generated code is :mod:`derive.backends`'.  See README.md in this folder.
"""
