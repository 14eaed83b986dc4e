"""Cross-built libraries on emulated Cortex-M (make embedded, make qemu-test, make bench).

The libraries of ``make embedded`` (build/embedded/<target>/<model>/lib<model>.a, built with
arm-none-eabi-gcc and -fstack-usage / -fcallgraph-info=su) are linked with the reference-vector
driver embedded/qemu_driver.c, the reset code embedded/startup.c and newlib's semihosting
library into one small image per target and model, which QEMU runs (mps2-an386: Cortex-M4F,
mps2-an500: Cortex-M7) with -icount.  The same driver built on the host with ``cc`` on the
same sources gives the reference: every status must be the same and every output agree to
the target's tolerance.  The image also times every call by the virtual clock (instructions)
and paints the stack; the static worst-case stack of every public function comes from the
call graphs of -fcallgraph-info=su.

    python -m derive.bench.embedded [--build DIR] [--models a,b] [--targets m4f,m7]

compares (exit 1 on a difference, 2 on a missing tool) and prints one line per target and
model; bench_embedded.py prints the tables.
"""

from __future__ import annotations

import argparse
import importlib.util
import re
import shutil
import subprocess
import sys
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

from derive.backends.build import STRICT_FLAGS

ROOT = Path(__file__).resolve().parents[2]
GENERATED = ROOT / "generated"
EMBEDDED = ROOT / "embedded"
DEFAULT_BUILD = ROOT / "build" / "embedded"
ARM_CC = "arm-none-eabi-gcc"
QEMU = "qemu-system-arm"
#: the icount shift: every instruction advances QEMU's virtual clock by 2**ICOUNT_SHIFT ns
#: (32 ns: the boards' 25 MHz timer ticks 0.8 times an instruction, and its 32 bits last
#: 5.4e9 instructions)
ICOUNT_SHIFT = 5
#: flags of the host build of the driver (the library's strict flags)
HOST_FLAGS = (*STRICT_FLAGS, "-fno-math-errno")
#: seconds one image may run in QEMU
QEMU_TIMEOUT = 120


@dataclass(frozen=True)
class Target:
    """One emulated controller and the precision of the library built for it."""

    name: str
    machine: str
    cpu: str
    arch: tuple[str, ...]
    real: str  # the library's floating type: "double" or "float" (the Makefile's REAL_<t>)


_M4F = ("-mcpu=cortex-m4", "-mthumb", "-mfloat-abi=hard", "-mfpu=fpv4-sp-d16")
TARGETS = {
    "m4f": Target("m4f", "mps2-an386", "Cortex-M4F", _M4F, "float"),
    "m7": Target("m7", "mps2-an500", "Cortex-M7",
                 ("-mcpu=cortex-m7", "-mthumb", "-mfloat-abi=hard", "-mfpu=fpv5-d16"),
                 "double"),
    "m4f-double": Target("m4f-double", "mps2-an386", "Cortex-M4F", _M4F, "double"),
}
#: normwise relative agreement of every output line of a target with the host build of the
#: same precision (newlib's libm against glibc's; measured maxima in the comments)
RTOL = {"double": 1e-13,  # 1.6e-15
        "float": 1e-5}  # 1.7e-6 (the float libraries of embedded-lib, before merging)


def models() -> list[str]:
    """The shipped models (derive/models/*.toml), sorted."""
    return sorted(p.stem for p in (ROOT / "derive" / "models").glob("*.toml"))


def missing_tools() -> list[str]:
    """The Debian packages whose programs are not installed (empty: all there)."""
    out = []
    if shutil.which(ARM_CC) is None:
        out += ["gcc-arm-none-eabi", "libnewlib-arm-none-eabi"]
    if shutil.which(QEMU) is None:
        out.append("qemu-system-arm")
    return out


def _abi(model: str):  # noqa: ANN202 - a module
    path = GENERATED / model / f"{model}_abi.py"
    spec = importlib.util.spec_from_file_location(f"_abi_{model}", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@dataclass(frozen=True)
class Library:
    """One model's library of one precision: what make embedded builds and the driver needs."""

    model: str
    real: str  # "double" or "float"
    prefix: str  # C prefix of its functions and types (paper, paper_float)
    runtime: str  # the runtime's prefix (hb, hbf)
    sources: tuple[Path, ...]  # generated sources (the model's, its control fast path)
    control: str | None  # the control fast path's header, if there is one

    @property
    def runtime_sources(self) -> list[Path]:
        return [p for p in (GENERATED / "runtime" / "hb_runtime.c",
                            GENERATED / "runtime" / "hb_delay.c") if p.is_file()]

    @property
    def float_flags(self) -> list[str]:
        return ["-DHB_FLOAT=1"] if self.real == "float" else []


def library(model: str, real: str) -> Library:
    """The library of ``model`` in precision ``real`` as the Makefile chooses it: the float
    one where generated/<model>/<model>_float.c exists, else the double one."""
    folder = GENERATED / model
    prefix = _abi(model).PREFIX
    if real == "float" and (folder / f"{model}_float.c").is_file():
        stem, prefix, runtime = f"{model}_float", f"{prefix}_float", "hbf"
        control = folder / f"{model}_control_float.c"
    else:
        real, stem, runtime = "double", model, "hb"
        control = folder / f"{model}_control.c"
    sources = (folder / f"{stem}.c", *((control,) if control.is_file() else ()))
    return Library(model, real, prefix, runtime, sources,
                   control.with_suffix(".h").name if control.is_file() else None)


def driver_defines(lib: Library, cases: int = 24) -> list[str]:
    abi = _abi(lib.model)
    header = lib.sources[0].with_suffix(".h").name
    out = [f"-DQD_MODEL={lib.prefix}", f"-DQD_MODEL_UPPER={lib.prefix.upper()}",
           f'-DQD_HEADER="{header}"', f"-DQD_REAL={lib.real}", f"-DQD_RUNTIME={lib.runtime}",
           f"-DQD_STATES={len(abi.STATES)}", f"-DQD_RHS_INPUTS={len(abi.RHS_INPUTS)}",
           f"-DQD_CONTROL_INPUTS={len(abi.CONTROL_INPUTS)}",
           f"-DQD_HAS_A={int('A' in abi.PARAMETER_FIELDS)}", f"-DQD_CASES={cases}",
           *lib.float_flags]
    if lib.control is not None:
        out.append(f'-DQD_CONTROL_HEADER="{lib.control}"')
    return out


def _run(cmd: Sequence[str], timeout: float = 300) -> subprocess.CompletedProcess:
    res = subprocess.run(list(cmd), capture_output=True, text=True, check=False,
                         timeout=timeout)
    if res.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)}\n{res.stdout[-2000:]}{res.stderr[-4000:]}")
    return res


def build_libraries(build: Path, jobs: int = 2, targets: Sequence[str] | None = None) -> None:
    """``make embedded`` into ``build`` (the Makefile's flags), all targets or ``targets``."""
    only = [f"EMBEDDED_TARGETS={' '.join(targets)}"] if targets is not None else []
    _run(["make", "-s", "-C", str(ROOT), f"-j{jobs}", "embedded", f"EMBEDDED_BUILD={build}",
          *only])


def built_library(target: Target, model: str, build: Path) -> Library:
    """The library make embedded built (its precision file says which)."""
    real = (build / target.name / model / "precision").read_text().strip()
    lib = library(model, real)
    if lib.real != real:
        raise RuntimeError(f"{target.name} {model}: built in {real}, no such library now")
    return lib


def link_image(target: Target, model: str, build: Path, cases: int = 24) -> Path:
    """The QEMU image of one target and model (driver + startup + the model's library)."""
    folder = build / target.name / model
    lib = built_library(target, model, build)
    elf = folder / "qemu_test.elf"
    _run([ARM_CC, *target.arch, "-std=c99", "-O2", "-Wall", "-Wextra", "-Werror",
          "-fno-math-errno", "--specs=rdimon.specs", "-nostartfiles",
          f"-T{EMBEDDED / 'mps2.ld'}", *driver_defines(lib, cases), "-DQD_MEASURE=1",
          f"-I{GENERATED / 'runtime'}", f"-I{GENERATED / model}",
          str(EMBEDDED / "startup.c"), str(EMBEDDED / "qemu_driver.c"),
          str(folder / f"lib{model}.a"), "-lm", "-o", str(elf)])
    return elf


def host_output(lib: Library, work: Path, cases: int = 24) -> str:
    """The driver's output on the host (cc, the library's sources)."""
    exe = work / f"host_{lib.prefix}"
    _run(["cc", *HOST_FLAGS, *driver_defines(lib, cases), f"-I{GENERATED / 'runtime'}",
          f"-I{GENERATED / lib.model}", str(EMBEDDED / "qemu_driver.c"),
          *map(str, lib.sources), *map(str, lib.runtime_sources), "-o", str(exe), "-lm"])
    return _run([str(exe)]).stdout


def qemu_output(target: Target, elf: Path) -> str:
    """The image's output under QEMU (semihosting on stdout, -icount)."""
    return _run([QEMU, "-M", target.machine, "-nographic", "-monitor", "none", "-serial",
                 "none", "-semihosting-config", "enable=on,target=native",
                 "-icount", f"shift={ICOUNT_SHIFT},align=off,sleep=off", "-kernel", str(elf)],
                timeout=QEMU_TIMEOUT).stdout


# --- comparing -------------------------------------------------------------------------------
def _value(word: str, real: str) -> float | int:
    import struct

    if word.startswith("i"):
        return int(word[1:])
    raw = int(word, 16)
    if real == "double":
        return struct.unpack("<d", raw.to_bytes(8, "little"))[0]
    return struct.unpack("<f", raw.to_bytes(4, "little"))[0]


def results(output: str, real: str) -> dict[tuple[str, int], tuple[int, list]]:
    """(function, case) -> (status, outputs) of a driver's output."""
    out: dict[tuple[str, int], tuple[int, list]] = {}
    for line in output.splitlines():
        parts = line.split()
        if len(parts) < 3 or parts[0] in ("max", "done", "calibration"):
            continue
        out[parts[0], int(parts[1])] = (int(parts[2]), [_value(w, real) for w in parts[3:]])
    return out


@dataclass
class Comparison:
    """Target against host: the calls compared, the differences, the largest deviation."""

    calls: int = 0
    mismatches: list[str] = field(default_factory=list)
    max_rel: float = 0.0
    statuses: dict[int, int] = field(default_factory=dict)


def compare(host: str, target: str, real: str, rtol: float) -> Comparison:
    h, t = results(host, real), results(target, real)
    cmp = Comparison()
    if not target.rstrip().endswith(f"done {len(h)}") and f"done {len(h)}" not in target:
        cmp.mismatches.append(f"the image did not finish: {target[-300:]!r}")
    for key in sorted(set(h) | set(t)):
        if key not in h or key not in t:
            cmp.mismatches.append(f"{key}: only on the {'host' if key in h else 'target'}")
            continue
        cmp.calls += 1
        (hs, hv), (ts, tv) = h[key], t[key]
        cmp.statuses[hs] = cmp.statuses.get(hs, 0) + 1
        if hs != ts or len(hv) != len(tv):
            cmp.mismatches.append(f"{key}: status {ts} ({len(tv)} outputs) on the target, "
                                  f"{hs} ({len(hv)}) on the host")
            continue
        ints = [(a, b) for a, b in zip(hv, tv, strict=True) if isinstance(a, int)]
        if any(a != b for a, b in ints):
            cmp.mismatches.append(f"{key}: integers {tv} on the target, {hv} on the host")
            continue
        floats = [(a, b) for a, b in zip(hv, tv, strict=True) if not isinstance(a, int)]
        if not floats:
            continue
        scale = max(abs(a) for a, _ in floats)
        dev = max(abs(a - b) for a, b in floats) / scale if scale > 0 else \
            max(abs(b) for _, b in floats)
        cmp.max_rel = max(cmp.max_rel, dev)
        if not dev <= rtol:
            cmp.mismatches.append(f"{key}: relative deviation {dev:.3g} > {rtol:g}: target "
                                  f"{tv}, host {hv}")
    return cmp


# --- measurements ---------------------------------------------------------------------------
def measured(output: str) -> dict[str, tuple[int, int, int]]:
    """function -> (worst instructions, worst stack bytes by painting, calls) of an image."""
    out = {}
    for line in output.splitlines():
        if line.startswith("max "):
            _, name, insns, stack, calls = line.split()
            out[name] = (int(insns), int(stack), int(calls))
    return out


_NODE = re.compile(r'^node: \{ title: "([^"]+)" label: "([^"]*)"')
_EDGE = re.compile(r'^edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)"')


def call_graph(ci_files: Sequence[Path]) -> tuple[dict[str, int | None], dict[str, set[str]]]:
    """Frames (bytes; None for a function without its own .ci node: libm, libgcc) and callees
    of every function of the given -fcallgraph-info=su files, by unqualified name."""
    frames: dict[str, int | None] = {}
    calls: dict[str, set[str]] = {}

    def short(title: str) -> str:
        return title.rsplit(":", 1)[-1].split(".")[0]

    for ci in ci_files:
        for line in ci.read_text().splitlines():
            if m := _NODE.match(line):
                name = short(m.group(1))
                size = re.search(r"\\n(\d+) bytes", m.group(2))
                if size is not None:
                    frames[name] = max(int(size.group(1)), frames.get(name) or 0)
                else:
                    frames.setdefault(name, None)
            elif m := _EDGE.match(line):
                calls.setdefault(short(m.group(1)), set()).add(short(m.group(2)))
    return frames, calls


def static_stack(function: str, frames: dict[str, int | None], calls: dict[str, set[str]],
                 indirect: set[str]) -> tuple[int | None, set[str]]:
    """The deepest sum of frames from ``function`` (None if the call graph has a cycle) and
    the external functions reached (no frame of their own: not counted).  An indirect call
    may reach any of ``indirect`` (the callbacks the model binds)."""
    external: set[str] = set()
    memo: dict[str, int | None] = {}

    def depth(name: str, path: tuple[str, ...]) -> int | None:
        if name in path:
            return None
        if name in memo:
            return memo[name]
        if name == "__indirect_call":
            succ = indirect
            own = 0
        else:
            own = frames.get(name)
            if own is None:
                external.add(name)
                return 0
            succ = calls.get(name, set())
        deepest = 0
        for callee in succ:
            d = depth(callee, (*path, name))
            if d is None:
                memo[name] = None
                return None
            deepest = max(deepest, d)
        memo[name] = own + deepest
        return memo[name]

    return depth(function, ()), external


def public_stack(target: Target, model: str, build: Path) -> dict[str, int | None]:
    """Static worst-case stack (bytes, own code) of every public function of a model."""
    folder = build / target.name
    lib = built_library(target, model, build)
    runtime = "hb_runtime_float.ci" if lib.real == "float" else "hb_runtime.ci"
    frames, calls = call_graph([*sorted((folder / model).glob("*.ci")),
                                folder / "runtime" / runtime])
    prefix = lib.prefix
    indirect = {n for n in frames if n.startswith("model_")}
    return {name.removeprefix(f"{prefix}_"): static_stack(name, frames, calls, indirect)[0]
            for name in frames if name.startswith(f"{prefix}_")
            and not name.endswith("_body")}


@dataclass
class Run:
    target: Target
    model: str
    library: Library
    comparison: Comparison
    measured: dict[str, tuple[int, int, int]]
    static_stack: dict[str, int | None]


def run_all(build: Path, names: Sequence[str], targets: Sequence[str],
            make: bool = True, cases: int = 24) -> list[Run]:
    """Build, run and compare every (target, model)."""
    if make:
        build_libraries(build)
    runs = []
    with tempfile.TemporaryDirectory() as tmp:
        host: dict[tuple[str, str], str] = {}
        for tname in targets:
            target = TARGETS[tname]
            for model in names:
                lib = built_library(target, model, build)
                key = (model, lib.real)
                if key not in host:
                    host[key] = host_output(lib, Path(tmp), cases)
                out = qemu_output(target, link_image(target, model, build, cases))
                runs.append(Run(target, model, lib,
                                compare(host[key], out, lib.real, RTOL[lib.real]),
                                measured(out), public_stack(target, model, build)))
    return runs


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m derive.bench.embedded",
                                 description=__doc__.split("\n\n")[0])
    ap.add_argument("--build", type=Path, default=DEFAULT_BUILD, help="make embedded's folder")
    ap.add_argument("--models", default=",".join(models()), help="comma-separated models")
    ap.add_argument("--targets", default=",".join(TARGETS), help="comma-separated targets")
    args = ap.parse_args(argv)
    if missing := missing_tools():
        print(f"error: not installed: {' '.join(missing)} (Debian packages)", file=sys.stderr)
        return 2
    names = [m for m in args.models.split(",") if m]
    targets = [t for t in args.targets.split(",") if t]
    if bad := [t for t in targets if t not in TARGETS] + [m for m in names if m not in models()]:
        print(f"error: unknown target or model: {', '.join(bad)}", file=sys.stderr)
        return 2
    failed = False
    for r in run_all(args.build.resolve(), names, targets):
        c = r.comparison
        ok = not c.mismatches
        failed |= not ok
        print(f"{r.target.name} ({r.target.machine}) {r.library.prefix} ({r.library.real}): "
              f"{c.calls} calls, statuses {dict(sorted(c.statuses.items()))}, largest "
              f"deviation from the host {c.max_rel:.2e} (tolerance {RTOL[r.library.real]:g}): "
              f"{'ok' if ok else 'FAILED'}")
        for m in c.mismatches[:20]:
            print(f"  {m}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
