"""Function specifications and their translation into plain template data (CSE + printing).

A :class:`FunctionSpec` says, in SymPy terms, what one generated function computes: its scalar
arguments with their domains, named intermediate stages (e.g. a, b, r_0 first, then rho_g and
p_ijk, then gamma), the outputs and the conditions the result requires.  :func:`c_function_data`
does the mathematics of code generation -- common-subexpression elimination per stage and
printing with :mod:`derive.codegen.c_printer` or :mod:`derive.codegen.casadi_printer`, each
statement wrapped to at most :data:`LINE_WIDTH` characters -- and returns dictionaries of
strings that the templates only lay out.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from functools import cache

import sympy as sp

from derive import symbols as S
from derive.codegen.c_printer import PRECISIONS, c_code
from derive.codegen.casadi_printer import casadi_code

#: no generated line is longer than this
LINE_WIDTH = 120


@dataclass(frozen=True)
class Target:
    """How one language writes ``lhs = rhs`` in a function body (for the line wrapping).

    Attributes:
        printer: one SymPy expression -> source text.
        head: the text before the right-hand side, with ``{lhs}`` for the name.
        tail: the text after it (``;`` in C).
        continuation: the indentation of continued lines.
        brackets: wrap a continued right-hand side in parentheses (Python).
        precision: the C precision (``"double"`` or ``"float"``, see
            :data:`derive.codegen.c_printer.PRECISIONS`) of the C targets.
    """

    printer: Callable[[sp.Expr], str]
    head: str
    tail: str
    continuation: str
    brackets: bool
    precision: str = "double"

    @property
    def real(self) -> str:
        """The C type of a real number in this target's precision."""
        return PRECISIONS[self.precision][0]

    def literal(self, text: str) -> str:
        """A floating literal (``"0.0"``) in this target's precision."""
        return text + PRECISIONS[self.precision][1]

    def statement_rhs(self, lhs: str, rhs: str) -> str:
        """``rhs`` broken into lines so that the statement fits :data:`LINE_WIDTH`."""
        first = len(self.head.format(lhs=lhs)) + (1 if self.brackets else 0)
        lines = wrap_expression(rhs, LINE_WIDTH - first - len(self.tail),
                                LINE_WIDTH - len(self.continuation) - len(self.tail))
        if len(lines) == 1:
            return lines[0]
        body = ("\n" + self.continuation).join(lines)
        return f"({body})" if self.brackets else body


def wrap_expression(text: str, first: int, width: int) -> list[str]:
    """Split a printed expression into lines of at most ``first`` (the first) and ``width``
    characters, before binary `` + `` and `` - `` (then, where a term is still too long, after
    ``*``)."""
    if len(text) <= first:
        return [text]
    pieces = re.split(r"(?= [+-] )", text)
    lines: list[str] = []
    current = pieces[0]
    for piece in pieces[1:]:
        room = first if not lines else width
        if len(current) + len(piece) <= room:
            current += piece
        else:
            lines.append(current)
            current = piece.lstrip()
    lines.append(current)
    out: list[str] = []
    for line in lines:
        room = first if not out else width
        while len(line) > room and "*" in line[:room]:
            cut = line.rindex("*", 0, room) + 1
            out.append(line[:cut])
            line = line[cut:]
            room = width
        out.append(line)
    return out


C_TARGET = Target(c_code, "    const double {lhs} = ", ";", "        ", False)
#: the same code in single precision (float, f-suffixed literals, sinf, sqrtf...)
C_FLOAT_TARGET = Target(lambda e: c_code(e, "float"), "    const float {lhs} = ", ";",
                        "        ", False, "float")
#: precision -> its C target
C_TARGETS = {"double": C_TARGET, "float": C_FLOAT_TARGET}
CASADI_TARGET = Target(casadi_code, "    {lhs} = ", "", "        ", True)

#: C names of the physical parameters, in struct order (the order of symbols.PHYSICAL)
PARAMETER_FIELDS: tuple[tuple[str, sp.Symbol, str], ...] = (
    ("k_t", S.k_t, "ankle stiffness k_t (Nm)"),
    ("mg", S.mg, "body weight m g (N)"),
    ("l", S.l, "heel to centre-of-mass distance l (m)"),
    ("J_A", S.J_A, "inertia about the ankle J_A (kg m^2)"),
    ("k_f", S.k_f, "foot torsional stiffness k_f (Nm)"),
    ("F", S.F, "foot-pressure gain F = K_f/J_A (kg^-1 m^-2)"),
    ("P", S.P, "position gain P = K_p/J_A (s^-2)"),
    ("D", S.D, "velocity gain D = K_d/J_A (s^-1)"),
    ("alpha", S.alpha, "active torque limit alpha (Nm)"),
)

#: domain name -> C condition that is true when the argument is *invalid* (argument name, the
#: literal zero of the precision)
DOMAINS: dict[str, Callable[[str, str], str]] = {
    "finite": lambda n, zero: f"!isfinite({n})",
    "positive": lambda n, zero: f"!(isfinite({n}) && {n} > {zero})",
    "nonnegative": lambda n, zero: f"!(isfinite({n}) && {n} >= {zero})",
}


@dataclass(frozen=True)
class Argument:
    """A scalar ``const double`` input: C name, the SymPy symbol it binds, its domain."""

    name: str
    symbol: sp.Symbol
    domain: str
    doc: str


@dataclass(frozen=True)
class Output:
    """One double output: C name (struct field or pointer argument), expression, description."""

    name: str
    expr: sp.Expr
    doc: str


@dataclass(frozen=True)
class Stage:
    """Named intermediate values, computed in order; later stages and outputs may use them."""

    comment: str
    values: tuple[tuple[sp.Symbol, sp.Expr], ...]


@dataclass(frozen=True)
class Requirement:
    """A condition on intermediate values; if it is false the function returns ``status``."""

    condition: sp.Basic
    status: str
    doc: str


@dataclass(frozen=True)
class FunctionSpec:
    """What a generated function computes, in SymPy terms (see the module docstring)."""

    name: str
    equation: str
    brief: str
    details: str
    arguments: tuple[Argument, ...]
    outputs: tuple[Output, ...]
    stages: tuple[Stage, ...] = ()
    requirements: tuple[Requirement, ...] = ()
    uses_parameters: bool = True
    #: if set, the outputs are fields of this struct, passed as one pointer ``out``
    output_struct: str | None = None
    #: if set (and no output_struct), the outputs are the entries of one array argument of
    #: this name, in order
    output_array: str | None = None
    #: docstring of the SymPy function the expression comes from (carried into the header)
    source: str = ""
    extra: dict = field(default_factory=dict)


def _cse_block(
    assignments: Sequence[tuple[str, sp.Expr]], prefix: str, target: Target
) -> tuple[list[tuple[str, str]], list[tuple[str, str]], int]:
    """CSE over one block; returns (intermediate lines, named lines, op count)."""
    repl, reduced, ops = _cse(tuple(e for _, e in assignments), prefix)

    def line(name: str, e: sp.Expr) -> tuple[str, str]:
        return name, target.statement_rhs(name, target.printer(e))

    inter = [line(str(sym), val) for sym, val in repl]
    named = [line(name, e) for (name, _), e in zip(assignments, reduced, strict=True)]
    return inter, named, ops


@cache
def _cse(exprs: tuple[sp.Expr, ...], prefix: str) -> tuple[list, list, int]:
    """The CSE of a block and its op count, the same for every target (C, CasADi): done once."""
    repl, reduced = sp.cse(list(exprs), symbols=sp.numbered_symbols(prefix), order="canonical")
    ops = sum(int(sp.count_ops(v)) for _, v in repl) + sum(int(sp.count_ops(e)) for e in reduced)
    return repl, reduced, ops


def _free_names(exprs: Sequence[sp.Basic]) -> set[sp.Symbol]:
    out: set[sp.Symbol] = set()
    for e in exprs:
        out |= e.free_symbols
    return out


def _prune(spec: FunctionSpec) -> list[Stage]:
    """Drop stage values nothing downstream uses (the C is compiled with -Werror)."""
    needed = _free_names([o.expr for o in spec.outputs] + [r.condition for r in spec.requirements])
    kept: list[Stage] = []
    for st in reversed(spec.stages):
        values = tuple((s, e) for s, e in st.values if s in needed)
        for _, e in values:
            needed |= e.free_symbols
        if values:
            kept.append(Stage(st.comment, values))
    return kept[::-1]


def c_function_data(spec: FunctionSpec, target: Target = C_TARGET,
                    parameter_fields: Sequence[tuple[str, sp.Symbol, str]] = PARAMETER_FIELDS
                    ) -> dict:
    """Plain data for the templates: signature pieces, checks, CSE'd stages, outputs.

    ``target`` prints and wraps the statements (C by default, or :data:`CASADI_TARGET`).
    ``parameter_fields`` are the fields of the parameter struct (C name, symbol, doc); the
    paper's nine by default, a described model adds e.g. its acceleration gain.
    """
    stages = _prune(spec)
    defined = {a.symbol for a in spec.arguments}
    for st in stages:
        defined |= {s for s, _ in st.values}
    all_exprs = [e for st in stages for _, e in st.values] + [o.expr for o in spec.outputs]
    all_exprs += [r.condition for r in spec.requirements]
    free = _free_names(all_exprs)
    params = [(name, sym) for name, sym, _ in parameter_fields if sym in free]
    unknown = free - defined - {sym for _, sym in params}
    if unknown:
        raise ValueError(f"{spec.name}: unbound symbols {sorted(map(str, unknown))}")
    if params and not spec.uses_parameters:
        raise ValueError(f"{spec.name}: uses parameters {params} but takes none")

    # rename every symbol to its C name (argument names may differ from SymPy names)
    rename: dict[sp.Symbol, sp.Symbol] = {}
    for a in spec.arguments:
        rename[a.symbol] = sp.Symbol(a.name, real=True)
    for name, sym in params:
        rename[sym] = sp.Symbol(name, real=True)

    def r(e: sp.Basic) -> sp.Basic:
        return e.xreplace(rename)

    blocks = []
    ops = 0
    for i, st in enumerate(stages):
        inter, named, n = _cse_block([(str(s), r(e)) for s, e in st.values], f"t{i}_", target)
        blocks.append({"comment": st.comment, "intermediates": inter, "named": named, "ops": n})
        ops += n
    inter, named, n = _cse_block([(f"r_{o.name}", r(o.expr)) for o in spec.outputs], "u",
                                  target)
    ops += n
    requirements = [
        {"condition": c_code(r(q.condition), target.precision), "status": q.status,
         "doc": q.doc}
        for q in spec.requirements
    ]
    return {
        "name": spec.name,
        "real": target.real,
        "equation": spec.equation,
        "brief": spec.brief,
        "details": [ln for ln in spec.details.strip().splitlines()],
        "source": [ln.strip() for ln in spec.source.strip().splitlines() if ln.strip()],
        "uses_parameters": spec.uses_parameters,
        "parameters": [{"name": n, "field": n,
                        "index": [f for f, _, _ in parameter_fields].index(n)}
                       for n, _ in params],
        "arguments": [
            {"name": a.name, "doc": a.doc,
             "invalid": DOMAINS[a.domain](a.name, target.literal("0.0")), "domain": a.domain}
            for a in spec.arguments
        ],
        "output_struct": spec.output_struct,
        "output_array": spec.output_array,
        "outputs": [
            {"name": o.name, "local": f"r_{o.name}", "doc": o.doc} for o in spec.outputs
        ],
        "blocks": blocks,
        "output_intermediates": inter,
        "output_values": named,
        "requirements": requirements,
        "finite_condition": _conjunction([f"isfinite(r_{o.name})" for o in spec.outputs]),
        "call_arguments": ", ".join(
            (["p"] if spec.uses_parameters else []) + [a.name for a in spec.arguments]
            + (["out"] if spec.output_struct else [spec.output_array] if spec.output_array
               else [o.name for o in spec.outputs])),
        "ops": ops,
    }


def _conjunction(terms: list[str]) -> str:
    """``a && b && ...`` for ``if (!(...))`` in a C body, broken before ``&&`` to fit."""
    lines, current = [], terms[0]
    for t in terms[1:]:
        if len(current) + len(t) + 4 > LINE_WIDTH - 18:
            lines.append(current)
            current = "&& " + t
        else:
            current += " && " + t
    return ("\n" + " " * 10).join([*lines, current])


def struct_fields(spec: FunctionSpec, real: str = "double") -> list[dict]:
    """Fields of the output struct of ``spec`` (all of the C type ``real``)."""
    return [{"type": real, "name": o.name, "doc": o.doc} for o in spec.outputs]


class ComplexLowering:
    """Split complex arithmetic into real arithmetic, one named intermediate per complex node.

    :meth:`split` maps a SymPy expression built from real symbols, ``I``, ``+``, ``*``,
    integer powers and ``exp`` to a pair (re, im) of real expressions.  Every complex
    sum, product, power and exponential becomes two real intermediates (``<tag>_<n>_re``,
    ``<tag>_<n>_im``), so the size stays linear in that of the expression; real
    subexpressions are kept whole.  :meth:`resolve` substitutes the intermediates back (the
    result shares its subexpressions, so it is a DAG of the same linear size, which the CSE
    of :func:`c_function_data` turns into straight-line code).
    """

    def __init__(self, tag: str) -> None:
        self.tag = tag
        self.values: list[tuple[sp.Symbol, sp.Expr]] = []
        self._memo: dict[sp.Basic, tuple[sp.Expr, sp.Expr]] = {}

    @staticmethod
    def _is_real(e: sp.Basic) -> bool:
        return not e.has(sp.I) and all(s.is_real for s in e.free_symbols)

    def _name(self, re: sp.Expr, im: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
        if im == 0 or re.is_Atom and im.is_Atom:
            return re, im
        n = len(self.values) // 2
        s_re, s_im = sp.symbols(f"{self.tag}_{n}_re {self.tag}_{n}_im", real=True)
        self.values += [(s_re, re), (s_im, im)]
        return s_re, s_im

    def _mul(self, u: tuple[sp.Expr, sp.Expr], v: tuple[sp.Expr, sp.Expr]
             ) -> tuple[sp.Expr, sp.Expr]:
        return self._name(u[0] * v[0] - u[1] * v[1], u[0] * v[1] + u[1] * v[0])

    def _power(self, z: tuple[sp.Expr, sp.Expr], n: int) -> tuple[sp.Expr, sp.Expr]:
        if n < 0:
            zr, zi = self._power(z, -n)
            mod2 = self._name(zr**2 + zi**2, sp.Integer(0))[0]
            return self._name(zr / mod2, -zi / mod2)
        result: tuple[sp.Expr, sp.Expr] | None = None
        base = z
        while n:
            if n & 1:
                result = base if result is None else self._mul(result, base)
            n >>= 1
            if n:
                base = self._mul(base, base)
        return result if result is not None else (sp.Integer(1), sp.Integer(0))

    def split(self, e: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
        """(re, im) of ``e`` in terms of real expressions and the stage's intermediates."""
        if e in self._memo:
            return self._memo[e]
        out: tuple[sp.Expr, sp.Expr]
        if self._is_real(e):
            out = (e, sp.Integer(0))
        elif e.is_Number or e is sp.I:
            re, im = e.as_real_imag()
            out = (re, im)
        elif e.is_Add:
            parts = [self.split(a) for a in e.args]
            out = self._name(sp.Add(*[p[0] for p in parts]), sp.Add(*[p[1] for p in parts]))
        elif e.is_Mul:
            real = [a for a in e.args if self._is_real(a)]
            cplx = [a for a in e.args if not self._is_real(a)]
            acc = self.split(cplx[0])
            for a in cplx[1:]:
                acc = self._mul(acc, self.split(a))
            factor = sp.Mul(*real)
            out = self._name(factor * acc[0], factor * acc[1])
        elif e.is_Pow and e.exp.is_Integer:
            out = self._power(self.split(e.base), int(e.exp))
        elif isinstance(e, sp.exp):
            ar, ai = self.split(e.args[0])
            mag = sp.exp(ar) if ar != 0 else sp.Integer(1)
            out = self._name(mag * sp.cos(ai), mag * sp.sin(ai))
        else:
            raise NotImplementedError(f"cannot split {type(e).__name__} into re/im: {e}")
        self._memo[e] = out
        return out

    def resolve(self, e: sp.Expr) -> sp.Expr:
        """``e`` with every intermediate replaced by its value (recursively)."""
        full: dict[sp.Symbol, sp.Expr] = {}
        for sym, val in self.values:
            full[sym] = val.xreplace(full)  # val holds earlier intermediates only
        return e.xreplace(full)
