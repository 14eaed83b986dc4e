"""Command-line wiring of the code generation: the ``derive`` subcommand.

:func:`register` adds ``derive`` to the main parser: write generated/ (one folder per shipped
model and the runtime; ``--output DIR`` writes elsewhere, ``--check`` compares instead and
fails with a diff and the command to run; ``--model NAME|FILE.toml`` only one model's folder
and the runtime).  The models are derived in parallel worker processes (``--jobs N``, default
the number of CPUs), each saying on stderr, in one line, what was derived and how long it took;
the files are the same whatever the number of jobs, and nothing is written unless every model
succeeded.  ``python -m derive.codegen`` runs it on its own.
"""

from __future__ import annotations

import argparse
import difflib
import os
import sys
import tempfile
from collections.abc import Callable, Sequence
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
    p.add_argument("--jobs", type=int, default=None, metavar="N",
                   help="derive up to N models at once, in separate processes (default: the "
                        "number of CPUs; 1: one after the other in this process); the output "
                        "does not depend on it")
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


def _summary(q: dict) -> str:
    """What a derivation gives, in a few words (for the progress line)."""
    return (f"D(lambda), frequency polynomial of degree {int(q['frequency_degree'].expr)}, "
            f"E1 of degree {int(q['elimination_degree'].expr)}, gamma and Delta by both "
            f"routes: {len(q)} quantities")


def _derivation(desc) -> tuple[dict, float, str]:  # noqa: ANN001 - a ModelDescription
    """(quantities, seconds, how) of one model: derived here or read from the cache."""
    import time

    from derive.cache import derived_in_this_process, model_quantities

    t0 = time.perf_counter()
    q = dict(model_quantities(desc))
    seconds = time.perf_counter() - t0
    how = "derived" if derived_in_this_process(desc) else "derivation read from the cache"
    return q, seconds, f"{how} ({_summary(q)}) in {seconds:.1f} s"


def _code(desc) -> tuple[dict[str, str], str]:  # noqa: ANN001 - a ModelDescription
    """(files, what the code took) of one model whose quantities this process has; the
    rendering is also kept in the cache (the folder the backends build from), unless the cache
    cannot take it (a full disk: the command's own output is what matters)."""
    import time

    from derive.codegen.generate import model_files, model_folder

    t0 = time.perf_counter()
    files = model_files(desc)
    try:
        model_folder(desc)  # the same files (model_files is cached in this process)
    except OSError:
        pass
    return files, f"code in {time.perf_counter() - t0:.1f} s ({len(files)} files)"


def derive_model(desc) -> tuple[dict[str, str], str]:  # noqa: ANN001 - a ModelDescription
    """Derive one model (or read its derivation from the cache) and render its folder:
    (relative path -> text, the progress line without its counter)."""
    _, _, derived = _derivation(desc)
    files, code = _code(desc)
    return files, f"{desc.name}: {derived}, {code}"


def _error_text(exc: BaseException) -> str:
    """``Type: first line of the message`` (the type alone without a message)."""
    text = str(exc).splitlines()[0] if str(exc) else ""
    return type(exc).__name__ + (f": {text}" if text else "")


def _error(desc, exc: BaseException) -> str:  # noqa: ANN001 - a ModelDescription
    return f"{desc.name}: {_error_text(exc)}"


def _derive_in_worker(index: int, desc) -> tuple:  # noqa: ANN001 - a ModelDescription
    """A worker's first task for a model: ("derived", index, quantities, line) or
    ("error", index, the error in one line)."""
    try:
        q, _, line = _derivation(desc)
    except Exception as exc:  # reported by the parent as one line
        return "error", index, _error(desc, exc)
    return "derived", index, q, line


def _code_in_worker(index: int, desc, quantities: dict) -> tuple:  # noqa: ANN001
    """A worker's second task for a model (in whichever worker is free): ("code", index,
    files, line) or ("error", index, the error in one line)."""
    from derive.cache import use_model_quantities

    try:
        use_model_quantities(desc, quantities)
        files, line = _code(desc)
    except Exception as exc:  # reported by the parent as one line
        return "error", index, _error(desc, exc)
    return "code", index, files, line


def default_jobs() -> int:
    """The CPUs this process may use."""
    try:
        return len(os.sched_getaffinity(0)) or 1
    except AttributeError:  # not on Linux
        return os.cpu_count() or 1


def _cost(desc) -> int:  # noqa: ANN001 - a ModelDescription
    """A rough order of the derivation's cost, to start the longest first: the resultant
    grows with the delays, acceleration feedback adds a variable."""
    return sum(c.delay for c in desc.channels) + (3 if desc.neutral else 0)


def rendered_models(descs: Sequence, jobs: int | None = None,
                    progress: Callable[[str], None] | None = None) -> dict[str, str]:
    """Every file of these models (derived, or read from the derivation cache) and of the
    runtime: up to ``jobs`` models at once in worker processes (default: the CPUs; 1 or one
    model: in this process).  ``progress`` gets one line per model as it is done (what was
    derived, how long derivation and code took).  The files do not depend on ``jobs``; a
    model that fails raises ValueError in one line, after stopping the others."""
    from derive.codegen.generate import runtime_files

    jobs = default_jobs() if jobs is None else jobs
    if jobs < 1:
        raise ValueError(f"--jobs must be at least 1, got {jobs}")
    n = len(descs)
    results: list[dict[str, str] | None] = [None] * n

    def done(k: int, line: str) -> None:
        if progress is not None:
            progress(f"[{k}/{n}] {line}")

    if jobs == 1 or n <= 1:
        for i, desc in enumerate(descs):
            results[i], line = derive_model(desc)
            done(i + 1, line)
    else:
        import multiprocessing
        from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait

        # fork: the workers start with SymPy and the package already imported
        method = "fork" if sys.platform == "linux" else "spawn"
        # every derivation first, the longest first; each model's code (a shorter task) is
        # queued when its derivation is done, so the short tasks fill the end of the run
        order = sorted(range(n), key=lambda i: -_cost(descs[i]))
        derived: dict[int, str] = {}
        pool = ProcessPoolExecutor(min(jobs, n), mp_context=multiprocessing.get_context(method))
        try:
            pending = {pool.submit(_derive_in_worker, i, descs[i]) for i in order}
            finished = 0
            while pending:
                ready, pending = wait(pending, return_when=FIRST_COMPLETED)
                for future in ready:
                    kind, i, *rest = future.result()
                    if kind == "error":
                        raise ValueError(f"deriving model {rest[0]} (run with --jobs 1 for "
                                         "the traceback)")
                    if kind == "derived":
                        quantities, derived[i] = rest
                        pending.add(pool.submit(_code_in_worker, i, descs[i], quantities))
                    else:
                        results[i], code = rest
                        finished += 1
                        done(finished, f"{descs[i].name}: {derived[i]}, {code}")
        except ValueError:
            raise
        except Exception as exc:  # a worker died (BrokenProcessPool), a task not sent
            raise ValueError(f"deriving the models: {_error_text(exc)}") from None
        finally:  # after an error: what is queued is dropped, what runs is waited for
            pool.shutdown(wait=True, cancel_futures=True)
    out = runtime_files()
    for files in results:
        out.update(files)
    return out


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
    files = rendered_models(descs, args.jobs,
                            progress=lambda line: print(line, file=sys.stderr, flush=True))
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
