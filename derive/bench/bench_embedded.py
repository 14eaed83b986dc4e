"""Worst-case instructions and stack of every public function on emulated Cortex-M:
``python -m derive.bench.bench_embedded`` (``make bench``).

Builds the libraries (``make embedded``), runs every model's QEMU image (derive.bench.embedded:
mps2-an386 = Cortex-M4F, mps2-an500 = Cortex-M7, -icount) on N random parameter sets around
point M plus the driver's edge cases, and prints per function

  * the largest instruction count of one call (QEMU's virtual clock under -icount: executed
    instructions, not cycles; calibrated in the image on a loop of known length);
  * the stack: static worst case from the call graph and frame sizes of -fcallgraph-info=su /
    -fstack-usage (the library's own frames; libm and libgcc not included: they have no .su),
    and the deepest stack measured by painting, everything included.

Every image's outputs are also compared with the host build (as make qemu-test).  Markdown
tables on stdout (``--json`` for JSON).  ``--write-costs`` also writes the worst cases of the
Cortex-M4F (float) and Cortex-M7 (double) runs into derive/codegen/embedded_costs.py, which
``make derive`` renders into every model's header (regenerate after writing it).  Skips,
saying why, without the cross tools.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence

from derive.bench import embedded as E

#: the data module of the generated headers' cost tables
COSTS_MODULE = E.ROOT / "derive" / "codegen" / "embedded_costs.py"
#: the targets whose worst cases go into the headers: the float library on the M4F, the
#: double one on the M7
HEADER_TARGETS = ("m4f", "m7")

#: the functions of the per-model summary table
SUMMARY = ("control_torque", "foot_moment", "rhs", "hopf_coefficients", "frequency_roots",
           "critical_delay", "hopf_point", "unstable_root_count")


def _k(n: int | None) -> str:
    if n is None:
        return "—"
    return f"{n:,}"


def tables(runs: Sequence[E.Run], detail_model: str = "paper") -> str:
    by = {(r.target.name, r.model): r for r in runs}
    targets = [t for t in E.TARGETS if any(k[0] == t for k in by)]
    models = sorted({r.model for r in runs})
    out = []
    heads = " | ".join(f"{E.TARGETS[t].cpu} ({E.TARGETS[t].real}) instr." for t in targets)
    stack_heads = " | ".join(f"{E.TARGETS[t].cpu} stack static / painted (B)" for t in targets)
    if any(r.model == detail_model for r in runs):
        out.append(f"Every public function of `{detail_model}` (worst case of one call):\n")
        out.append(f"| function | {heads} | {stack_heads} |")
        out.append("|---|" + "---|" * (2 * len(targets)))
        names = list(by[targets[0], detail_model].measured)
        for name in names:
            cells = [_k(by[t, detail_model].measured.get(name, (None,))[0]) for t in targets]
            for t in targets:
                r = by[t, detail_model]
                painted = r.measured.get(name, (0, None))[1]
                cells.append(f"{_k(r.static_stack.get(name))} / {_k(painted)}")
            out.append(f"| `{name}` | " + " | ".join(cells) + " |")
        out.append("")
    order = " / ".join(f"{E.TARGETS[t].cpu} {E.TARGETS[t].real}" for t in targets)
    out.append(f"Every model, worst-case instructions of one call ({order}):\n")
    out.append("| model | " + " | ".join(f"`{f}`" for f in SUMMARY) + " | stack (B, painted) |")
    out.append("|---|" + "---|" * (len(SUMMARY) + 1))
    for model in models:
        cells = []
        for f in SUMMARY:
            cells.append(" / ".join(_k(by[t, model].measured.get(f, (None,))[0])
                                    for t in targets))
        deepest = " / ".join(_k(max(v[1] for v in by[t, model].measured.values()))
                             for t in targets)
        out.append(f"| `{model}` | " + " | ".join(cells) + f" | {deepest} |")
    return "\n".join(out)


def costs_module(runs: Sequence[E.Run], cases: int) -> str:
    """The text of derive/codegen/embedded_costs.py: (model, target, function) -> (worst
    instructions, worst painted stack in bytes) of the HEADER_TARGETS runs, in the driver's
    order."""
    lines = ['"""Worst case of one call of every public function on emulated Cortex-M, measured by',
             "``python -m derive.bench.bench_embedded --write-costs`` (QEMU -icount executed",
             "instructions; deepest painted stack in bytes) and rendered into the generated",
             'headers by ``make derive``.  Written by the benchmark: do not edit by hand."""',
             "", "#: random parameter sets of the measurement (plus the driver's edge cases)",
             f"CASES = {cases}", "#: (model, target, function) -> (instructions, stack bytes)",
             "COSTS: dict[tuple[str, str, str], tuple[int, int]] = {"]
    for r in sorted(runs, key=lambda r: (r.model, r.target.name)):
        if r.target.name not in HEADER_TARGETS:
            continue
        for name, (insns, stack, _) in r.measured.items():
            lines.append(f'    ("{r.model}", "{r.target.name}", "{name}"): ({insns}, {stack}),')
    lines.append("}")
    return "\n".join(lines) + "\n"


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m derive.bench.bench_embedded",
                                 description=__doc__.split("\n\n")[0])
    ap.add_argument("--cases", type=int, default=100, help="random parameter sets (100)")
    ap.add_argument("--models", default=",".join(E.models()))
    ap.add_argument("--targets", default=",".join(E.TARGETS))
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--write-costs", action="store_true",
                    help="write derive/codegen/embedded_costs.py (needs the m4f and m7 targets)")
    args = ap.parse_args(argv)
    if args.write_costs and not set(HEADER_TARGETS) <= set(args.targets.split(",")):
        print(f"error: --write-costs needs the targets {', '.join(HEADER_TARGETS)}",
              file=sys.stderr)
        return 2
    if missing := E.missing_tools():
        print(f"bench_embedded: skipped, not installed: {' '.join(missing)} (Debian packages)")
        return 0
    runs = E.run_all(E.DEFAULT_BUILD, args.models.split(","), args.targets.split(","),
                     cases=args.cases)
    bad = [f"{r.target.name} {r.model}: {m}" for r in runs for m in r.comparison.mismatches]
    if args.json:
        print(json.dumps([{"target": r.target.name, "cpu": r.target.cpu, "real": r.target.real,
                           "model": r.model, "measured": r.measured,
                           "static_stack": r.static_stack,
                           "max_deviation": r.comparison.max_rel} for r in runs], indent=1))
    else:
        print(f"## Emulated Cortex-M (QEMU -icount), worst case over {args.cases} random "
              f"parameter sets and the edge cases\n")
        print(tables(runs))
        print(f"\nlargest deviation from the host build: "
              f"{max(r.comparison.max_rel for r in runs):.2e}; mismatches: {len(bad)}")
    for b in bad[:20]:
        print(f"  {b}", file=sys.stderr)
    if args.write_costs and not bad:
        COSTS_MODULE.write_text(costs_module(runs, args.cases))
        print(f"wrote {COSTS_MODULE} (run make derive)", file=sys.stderr)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
