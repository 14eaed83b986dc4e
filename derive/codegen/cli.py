"""Command-line wiring of the code generation: the ``derive`` subcommand.

:func:`register` adds ``derive`` to the main parser: write generated/ (one folder per shipped
model and the runtime; ``--output DIR`` writes elsewhere, ``--check`` compares instead and
fails with a diff and the command to run; ``--model NAME|FILE.toml`` only one model's folder
and the runtime).  ``python -m derive.codegen`` runs it on its own.
"""

from __future__ import annotations

import argparse
import difflib
import sys
import tempfile
from collections.abc import Sequence
from pathlib import Path

REGENERATE_COMMAND = "make derive  (or: python -m derive derive)"


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``derive`` subcommand (regenerate generated/) to a subparsers object."""
    p = subparsers.add_parser(
        "derive", help="write generated/ (C and CasADi of every model, and the C runtime)",
        description="Derive every shipped model, render the templates into one folder per "
                    "model and copy the C runtime (default folder: ./generated).")
    p.add_argument("--output", type=Path, default=None, metavar="DIR",
                   help="write into DIR (default: generated/ in the working directory)")
    p.add_argument("--check", action="store_true",
                   help="do not write: regenerate into a temporary directory and fail with a "
                        "diff if generated/ (or --output DIR) is stale")
    p.add_argument("--model", default=None, metavar="NAME|FILE.toml",
                   help="only the folder <name>/ of one model description (a shipped name or a "
                        "TOML file, see derive/models/) and runtime/, under --output DIR")
    p.set_defaults(func=run_derive)


def _tree(root: Path) -> dict[str, bytes]:
    return {str(f.relative_to(root)): f.read_bytes() for f in sorted(root.rglob("*"))
            if f.is_file() and "__pycache__" not in f.parts}


def compare_trees(expected: Path, actual: Path) -> list[str]:
    """Unified diffs (and missing/extra files) between two directory trees, both ways."""
    a, b = _tree(expected), _tree(actual)
    out: list[str] = []
    for rel in sorted(set(a) | set(b)):
        if rel not in b:
            out.append(f"missing in {actual}: {rel}")
        elif rel not in a:
            out.append(f"extra in {actual} (not generated): {rel}")
        elif a[rel] != b[rel]:
            diff = difflib.unified_diff(
                b[rel].decode("utf-8", "replace").splitlines(keepends=True),
                a[rel].decode("utf-8", "replace").splitlines(keepends=True),
                fromfile=f"{actual}/{rel}", tofile=f"regenerated/{rel}", n=2)
            out.append("".join(diff))
    return out


def _rendered(descs: list, verbose: bool) -> dict[str, str]:
    """Every file of these models and the runtime, saying what each model took."""
    import time

    from derive.cache import model_quantities
    from derive.codegen.generate import model_files, runtime_files

    files = runtime_files()
    for desc in descs:
        t0 = time.perf_counter()
        model_quantities(desc)
        t1 = time.perf_counter()
        mine = model_files(desc)
        t2 = time.perf_counter()
        files.update(mine)
        if verbose:
            print(f"{desc.name}: derivation {t1 - t0:.1f} s, code {t2 - t1:.1f} s "
                  f"({len(mine)} files)", flush=True)
    return files


def run_derive(args: argparse.Namespace) -> int:
    from derive import models
    from derive.codegen.generate import DEFAULT_OUTPUT, write_files

    target = Path(args.output if args.output is not None else DEFAULT_OUTPUT)
    if args.model is not None:
        descs = [models.load(args.model)]
        from derive.codegen.functions import c_prefix

        c_prefix(descs[0])  # a name that cannot name C code is refused before any work
    else:
        descs = [models.load(n) for n in models.shipped_models()]
    if args.output is not None and not target.is_dir():
        raise ValueError(f"output directory does not exist: {target}")
    files = _rendered(descs, verbose=not args.check)
    tops = sorted({rel.split("/")[0] for rel in files})
    if not args.check:
        write_files(files, target)
        print(f"wrote {len(files)} files under {target}/ ({', '.join(tops)})")
        if args.model is None:
            for rel in sorted(set(_tree(target)) - set(files)):
                print(f"warning: {target}/{rel} is not generated any more; remove it",
                      file=sys.stderr)
        return 0
    with tempfile.TemporaryDirectory() as tmp:
        write_files(files, Path(tmp))
        problems = []
        for top in tops if args.model is not None else ["."]:
            if not (target / top).is_dir():
                problems.append(f"missing: {target / top}")
            else:
                problems += compare_trees(Path(tmp) / top, target / top)
    if problems:
        sys.stdout.write("\n".join(problems) + "\n")
        command = REGENERATE_COMMAND if args.model is None and args.output is None else \
            "python -m derive derive" + (f" --model {args.model}" if args.model else "") \
            + (f" --output {args.output}" if args.output else "")
        print(f"error: {target} is stale; run: {command}", file=sys.stderr)
        return 1
    print(f"{target} is up to date")
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m derive.codegen")
    sub = parser.add_subparsers(dest="command", required=True)
    register(sub)
    args = parser.parse_args(argv)
    try:
        return int(args.func(args))
    except (ValueError, OSError) as exc:  # DescriptionError, BuildError, a bad output folder
        print(f"error: {str(exc).splitlines()[0]}", file=sys.stderr)
        return 2
