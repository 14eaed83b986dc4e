"""Layout rules of the generated code: no line over 120 characters; templates hold
presentation only (no C ``while``, at most a handful of ``for`` loops in all of them); the C of
every model compiles and links with the strict flags from generated/<model>/ and
generated/runtime/ alone (libm only) with every public function defined, and its header
compiles on its own, as C and as C++."""

from __future__ import annotations

import re
import shutil
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest
from codegen_helpers import GENERATED, HAVE_CC, MODELS, PUBLIC_API, compile_c

from derive.backends.build import STRICT_FLAGS
from derive.codegen.render import TEMPLATE_DIR
from derive.codegen.specs import LINE_WIDTH

MAX_LINE = 120
#: C loops allowed in all templates together (the batch wrappers); algorithms are runtime code
MAX_TEMPLATE_FOR_LOOPS = 4
CXX = shutil.which("g++") or shutil.which("c++")

needs_cc = pytest.mark.skipif(not HAVE_CC, reason="no C compiler")


def public_functions(name: str) -> list[str]:
    """Every function the header declares: ``hb_status <name>_...(`` and ``void <name>_...(``."""
    header = (GENERATED / name / f"{name}.h").read_text()
    return re.findall(rf"^(?:hb_status|void) ({name}_\w+)\(", header, re.M)


def test_no_generated_line_is_longer_than_120_characters():
    assert LINE_WIDTH <= MAX_LINE
    long = []
    files = sorted(f for f in GENERATED.rglob("*") if f.is_file() and f.suffix in
                   (".c", ".h", ".py"))
    assert len(files) == 10 * len(MODELS) + 4  # see test_golden.SUFFIXES, RUNTIME_FILES
    for f in files:
        for i, line in enumerate(f.read_text("utf-8").splitlines(), 1):
            if len(line) > MAX_LINE:
                long.append(f"{f.relative_to(GENERATED)}:{i}: {len(line)} characters")
    assert not long, "\n".join(long[:30])


def test_templates_hold_presentation_only():
    templates = sorted(TEMPLATE_DIR.rglob("*.jinja"))
    assert templates
    fors = 0
    for t in templates:
        text = t.read_text("utf-8")
        # Jinja tags are presentation ({% for %} over data); C code is everything else
        c_text = re.sub(r"\{%.*?%\}|\{\{.*?\}\}|\{#.*?#\}", " ", text, flags=re.S)
        assert not re.search(r"\bwhile\s*\(", c_text), f"{t.name}: a C while loop"
        assert not re.search(r"\bdo\s*\{", c_text), f"{t.name}: a C do loop"
        assert not re.search(r"\bgoto\b", c_text), f"{t.name}: a goto"
        fors += len(re.findall(r"\bfor\s*\(", c_text))
    assert fors <= MAX_TEMPLATE_FOR_LOOPS, f"{fors} C for loops in the templates"


def _strict_build(name: str, tmp: Path) -> list[str]:
    """Problems of the strict builds of one model (empty if none)."""
    folder, runtime = GENERATED / name, GENERATED / "runtime"
    fns = public_functions(name)
    main = tmp / f"{name}_main.c"
    table = ",\n    ".join(f"(any_function){f}" for f in fns)
    main.write_text(
        f'#include "{name}.h"\n\ntypedef void (*any_function)(void);\n\n'
        f"static const any_function every_public_function[] = {{\n    {table}\n}};\n\n"
        "int main(void)\n{\n"
        f"    {name}_params p = {{0}};\n"
        "    return every_public_function[0] == 0 || "
        f"{name}_check_parameters(&p) != HB_INVALID_PARAMETER;\n}}\n")
    problems = []
    res = compile_c([folder / f"{name}.c", runtime / "hb_runtime.c", main], [folder, runtime],
                    tmp / f"{name}_main")
    if res.returncode != 0 or res.stderr:
        problems.append(f"{' '.join(res.args)}\n{res.stdout}{res.stderr}")
    alone = tmp / f"{name}_header_alone.c"
    alone.write_text(f'#include "{name}.h"\n')
    res = compile_c([alone], [folder, runtime], tmp / f"{name}_header.o", extra=["-c"])
    if res.returncode != 0 or res.stderr:
        problems.append(f"header alone: {' '.join(res.args)}\n{res.stderr}")
    if CXX:
        cpp = tmp / f"{name}_header.cpp"
        cpp.write_text(f'#include "{name}.h"\n\nint main()\n{{\n    {name}_params p = {{}};\n'
                       f"    return {name}_check_parameters(&p) == HB_OK;\n}}\n")
        res = compile_c([cpp], [folder, runtime], tmp / f"{name}_header_cpp.o", compiler_cmd=CXX,
                        flags=["-std=c++11", "-Wall", "-Wextra", "-Werror", "-pedantic", "-O2"],
                        extra=["-c"])
        if res.returncode != 0 or res.stderr:
            problems.append(f"header as C++: {' '.join(res.args)}\n{res.stderr}")
    return problems


@needs_cc
def test_every_model_compiles_with_the_strict_flags_alone(tmp_path):
    assert STRICT_FLAGS == ("-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-O2")
    for name in MODELS:
        assert public_functions(name) == [f"{name}_{f}" for f in PUBLIC_API], name
    with ThreadPoolExecutor(max_workers=2) as pool:
        results = dict(zip(MODELS, pool.map(lambda n: _strict_build(n, tmp_path), MODELS),
                           strict=True))
    failed = {n: p for n, p in results.items() if p}
    assert not failed, "\n\n".join(f"{n}:\n" + "\n".join(p) for n, p in failed.items())
