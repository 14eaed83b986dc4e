"""Code generation (issue 3): SymPy expressions -> Jinja templates -> C99 and CasADi.

Layout (after SymForce): :mod:`.c_printer` and :mod:`.casadi_printer` print expressions,
:mod:`.codegen_util` does the CSE and turns a function specification into plain data,
:mod:`.functions` says which derived quantities become which generated functions,
:mod:`.render` holds the single Jinja environment and :mod:`.generate` writes ``generated/``.
:mod:`.loader` compiles the generated C on first use (ctypes), :mod:`.casadi_backend`
evaluates the generated CasADi functions, and :mod:`.cli` wires the ``derive`` subcommand and
the ``--backend`` option.  See README.md in this folder.
"""
