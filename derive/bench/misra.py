"""MISRA C:2012 evidence for the generated C and the runtime (issue 11 item 6).

cppcheck's MISRA addon (``cppcheck --addon=misra``, Debian's cppcheck) over every shipped
model's generated sources and the runtime, with the deviations of
``docs/misra-deviations.txt`` given to cppcheck as its suppressions list
(``--suppressions-list``: one ``misra-c2012-<rule>:<file>[:<line>]`` a line, each with a
``#`` or ``//`` comment giving the rationale).  The addon alone cannot say whether a rule is
required (it is shipped without the rule texts), so the categories of MISRA C:2012 (with
amendments 1 and 2) are listed here: the mandatory and advisory rules below, every other
rule required.  Reported: every finding left after the deviations, by category.

    python -m derive.bench.misra          # exit 1 if a required or mandatory finding is left

Also clang-tidy's bugprone-* and cert-* checks over the same sources (``--clang-tidy``).
"""

from __future__ import annotations

import argparse
import re
import shutil
import subprocess
import sys
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
GENERATED = ROOT / "generated"
DEVIATIONS = ROOT / "docs" / "misra-deviations.txt"

#: MISRA C:2012 rules of category mandatory (amendments 1, 2 included)
MANDATORY = frozenset({"9.1", "12.5", "13.6", "17.3", "17.4", "17.6", "19.1", "21.13",
                       "21.17", "21.18", "21.19", "21.20", "22.2", "22.4", "22.5", "22.6"})
#: MISRA C:2012 rules of category advisory; every rule in neither set is required
ADVISORY = frozenset({"1.2", "2.3", "2.4", "2.5", "2.6", "2.7", "4.2", "5.9", "8.7", "8.9",
                      "8.11", "8.13", "10.5", "11.4", "11.5", "12.1", "12.3", "12.4", "13.3",
                      "13.4", "15.1", "15.4", "15.5", "17.5", "17.8", "18.4", "18.5", "19.2",
                      "20.1", "20.5", "20.10", "21.12"})


def category(rule: str) -> str:
    """'mandatory', 'required' or 'advisory' of a MISRA C:2012 rule number ('17.2')."""
    if rule in MANDATORY:
        return "mandatory"
    return "advisory" if rule in ADVISORY else "required"


@dataclass(frozen=True)
class Finding:
    rule: str
    file: str
    line: int

    @property
    def category(self) -> str:
        return category(self.rule)

    def __str__(self) -> str:
        return f"misra-c2012-{self.rule} ({self.category}) {self.file}:{self.line}"


def sources(models: Sequence[str] | None = None) -> list[Path]:
    """The runtime and every model's generated C sources (relative to the repository)."""
    runtime = sorted((GENERATED / "runtime").glob("*.c"))
    out = []
    for folder in sorted(p for p in GENERATED.iterdir() if p.is_dir() and p.name != "runtime"):
        if models is not None and folder.name not in models:
            continue
        out += sorted(folder.glob("*.c"))
    return runtime + out


def configurations(models: Sequence[str] | None = None) -> list[tuple[list[str], list[Path]]]:
    """(preprocessor flags, files) of the two builds: the double one (the runtime as it is,
    the models' double sources) and the float one (the runtime with -DHB_FLOAT=1, the
    models' *_float.c).  cppcheck checks one configuration each (left to itself it merges
    every #if branch of a file, and takes the double and float typedefs of one file for two
    declarations of a name)."""
    files = sources(models)
    runtime = [f for f in files if f.parent.name == "runtime"]
    models_ = [f for f in files if f.parent.name != "runtime"]
    double = [f for f in models_ if not f.stem.endswith("_float")]
    single = [f for f in models_ if f.stem.endswith("_float")]
    out = [(["-UHB_FLOAT"], runtime + double)]
    if single:
        out.append((["-DHB_FLOAT=1"], runtime + single))
    return out


def run_all_configurations(deviations: Path | None = DEVIATIONS) -> list[Finding]:
    """run_cppcheck over both configurations of every model and the runtime."""
    found: set[Finding] = set()
    for flags, files in configurations():
        found.update(run_cppcheck(files, deviations, flags=flags))
    return sorted(found, key=lambda f: (f.file, f.line, f.rule))


def _rel(path: Path) -> str:
    """``path`` relative to the repository if it is inside it."""
    p = path.resolve()
    return str(p.relative_to(ROOT)) if p.is_relative_to(ROOT) else str(p)


def run_cppcheck(files: Sequence[Path], deviations: Path | None = DEVIATIONS,
                 defines: Sequence[str] = (), flags: Sequence[str] = ()) -> list[Finding]:
    """The MISRA findings of cppcheck on ``files`` (include paths: their folders and the
    runtime's) left after the deviations; ``flags`` are further -D/-U options."""
    cppcheck = shutil.which("cppcheck")
    if cppcheck is None:
        raise FileNotFoundError("cppcheck not installed (Debian: apt-get install cppcheck)")
    includes = sorted({_rel(f.parent) for f in files} | {_rel(GENERATED / "runtime")})
    with tempfile.TemporaryDirectory() as tmp:
        cmd = [cppcheck, "--addon=misra", "--std=c99", "--quiet", "--inline-suppr",
               f"--cppcheck-build-dir={tmp}", "--template={id}:{file}:{line}",
               *(f"-I{i}" for i in includes), *(f"-D{d}" for d in defines), *flags]
        if deviations is not None:
            cmd.append(f"--suppressions-list={deviations}")
        # paths relative to the repository, as the deviations name them (and the same for
        # the include folders: a header reached by two spellings of its path is two files
        # to the addon's cross-unit rules 5.6, 5.7, 8.5)
        names = [_rel(f) for f in files]
        res = subprocess.run([*cmd, *names], capture_output=True, text=True, check=False,
                             cwd=ROOT)
    if res.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)}: {res.stderr[-2000:]}")
    out = []
    for m in re.finditer(r"^misra-c2012-([0-9.]+):([^:\n]+):(\d+)", res.stderr, re.M):
        path = Path(m.group(2))
        if path.is_absolute() and path.resolve().is_relative_to(ROOT):
            path = path.resolve().relative_to(ROOT)
        out.append(Finding(m.group(1), str(path), int(m.group(3))))
    return sorted(set(out), key=lambda f: (f.file, f.line, f.rule))


def deviation_lines(path: Path = DEVIATIONS) -> list[tuple[str, str]]:
    """(suppression, rationale) of every non-comment line of the deviations file."""
    out = []
    for line in path.read_text().splitlines():
        s = line.strip()
        if not s or s.startswith(("#", "//")):
            continue
        m = re.match(r"^(\S+)\s*(?:#|//)\s*(.*)$", s)
        out.append((m.group(1), m.group(2).strip()) if m else (s, ""))
    return out


def deviated(finding: Finding, deviations: Sequence[tuple[str, str]]) -> bool:
    """Whether one of ``deviations`` (deviation_lines()) suppresses ``finding``, as cppcheck
    matches them: the id, the file as a glob (* and ? match across folders), the line if
    given."""
    from fnmatch import fnmatchcase

    for suppression, _ in deviations:
        rule, _, rest = suppression.removeprefix("misra-c2012-").partition(":")
        file, _, line = rest.partition(":")
        if rule == finding.rule and fnmatchcase(finding.file, file or "*") \
                and (not line or int(line) == finding.line):
            return True
    return False


#: clang-tidy's checks: bugprone-* and cert-* without bugprone-easily-swappable-parameters (a
#: naming heuristic that flags every pair of adjacent double arguments of the documented API;
#: the repository's .clang-tidy says the same)
TIDY_CHECKS = "-*,bugprone-*,cert-*,-bugprone-easily-swappable-parameters"


def run_clang_tidy(files: Sequence[Path], checks: str = TIDY_CHECKS,
                   defines: Sequence[str] = ()) -> list[str]:
    """clang-tidy's warnings (``file:line:col: warning: ... [check]``) on ``files``."""
    tidy = shutil.which("clang-tidy")
    if tidy is None:
        raise FileNotFoundError("clang-tidy not installed (Debian: apt-get install clang-tidy)")
    includes = sorted({str(f.parent) for f in files} | {str(GENERATED / "runtime")})
    res = subprocess.run([tidy, "--quiet", f"--checks={checks}", "--warnings-as-errors=",
                          *map(str, files), "--", "-std=c99",
                          *(f"-I{i}" for i in includes), *(f"-D{d}" for d in defines)],
                         capture_output=True, text=True, check=False, cwd=ROOT)
    return sorted(set(re.findall(r"^(\S+:\d+:\d+: warning: .*\[[\w.,-]+\])$", res.stdout,
                                 re.M)))


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m derive.bench.misra",
                                 description=__doc__.split("\n\n")[0])
    ap.add_argument("--all", action="store_true", help="also list the advisory findings")
    ap.add_argument("--clang-tidy", action="store_true", help="also run clang-tidy")
    args = ap.parse_args(argv)
    try:
        findings = run_all_configurations()
    except FileNotFoundError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    counts: dict[str, dict[str, int]] = {}
    for f in findings:
        counts.setdefault(f.category, {}).setdefault(f.rule, 0)
        counts[f.category][f.rule] += 1
    for cat in ("mandatory", "required", "advisory"):
        rules = counts.get(cat, {})
        print(f"{cat}: {sum(rules.values())} findings "
              f"{dict(sorted(rules.items(), key=lambda kv: [int(x) for x in kv[0].split('.')]))}")
    for f in findings:
        if f.category != "advisory" or args.all:
            print(f"  {f}")
    bad = any(f.category != "advisory" for f in findings)
    if args.clang_tidy:
        warnings = run_clang_tidy(sources())
        print(f"clang-tidy bugprone-*, cert-*: {len(warnings)} warnings")
        for w in warnings:
            print(f"  {w}")
        bad |= bool(warnings)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
