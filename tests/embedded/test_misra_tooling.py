"""MISRA C:2012 evidence (issue 11 item 6), the tooling side (derive.bench.misra; the library's
own check is tests/codegen/test_misra.py): cppcheck's MISRA addon over every model's generated
C and the runtime leaves no required or mandatory finding outside docs/misra-deviations.txt
(cppcheck's suppressions-list format, every line with its rationale); clang-tidy's bugprone-*
and cert-* checks are clean on the library (that the library compiles with -Wfloat-equal, in
both precisions, is tests/codegen/test_misra.py's test_no_float_equal_comparison).  Each
tool is first shown to find a planted violation (so that a silent tool cannot pass)."""

from __future__ import annotations

import re
import shutil
from fnmatch import fnmatch

import pytest

from derive.bench.misra import (
    DEVIATIONS,
    GENERATED,
    ROOT,
    TIDY_CHECKS,
    Finding,
    category,
    deviated,
    deviation_lines,
    run_all_configurations,
    run_clang_tidy,
    run_cppcheck,
    sources,
)

HAVE_CPPCHECK = shutil.which("cppcheck") is not None
HAVE_TIDY = shutil.which("clang-tidy") is not None
needs_cppcheck = pytest.mark.skipif(not HAVE_CPPCHECK, reason="cppcheck not installed "
                                    "(Debian: apt-get install cppcheck; .ci/run installs it)")
needs_tidy = pytest.mark.skipif(not HAVE_TIDY, reason="clang-tidy not installed (Debian: "
                                "apt-get install clang-tidy; .ci/run installs it)")

#: planted violations: a switch without default (16.4, required), recursion (17.2, required),
#: a goto (15.1, advisory)
BAD = """\
int bad_switch(int x);
int bad_recursion(int n);
int bad_goto(int x);
int bad_switch(int x)
{
    int y = 0;
    switch (x) {
    case 1:
        y = 2;
        break;
    }
    return y;
}
int bad_recursion(int n)
{
    return (n > 0) ? bad_recursion(n - 1) : 0;
}
int bad_goto(int x)
{
    if (x > 0) {
        goto out;
    }
    x = 1;
out:
    return x;
}
"""


def test_the_categories_of_the_rules_of_the_issue():
    assert category("17.2") == category("16.4") == category("10.1") == "required"
    assert category("15.5") == category("12.1") == category("15.1") == "advisory"
    assert category("9.1") == category("17.3") == "mandatory"


def test_every_deviation_names_a_misra_rule_and_a_shipped_file_and_gives_a_rationale():
    lines = deviation_lines()
    for suppression, rationale in lines:
        m = re.fullmatch(r"misra-c2012-(\d+\.\d+):([^:]+)(?::(\d+))?", suppression)
        assert m is not None, suppression
        shipped = [*sources(), *sorted((GENERATED / "runtime").glob("*.h"))]  # headers too
        files = [f for f in shipped if fnmatch(str(f.relative_to(ROOT)), m.group(2))]
        assert files, f"{suppression}: no such file"
        assert len(rationale.split()) >= 5, f"{suppression}: no rationale"
    # each deviation is needed: without the file the finding is there (checked below)


@needs_cppcheck
def test_cppcheck_finds_planted_violations_and_the_deviations_format_suppresses_them(
        tmp_path):
    bad = tmp_path / "bad.c"
    bad.write_text(BAD)
    found = {f.rule for f in run_cppcheck([bad], deviations=None)}
    assert {"16.4", "17.2", "15.1"} <= found, found
    sup = tmp_path / "deviations.txt"
    sup.write_text(f"# planted\nmisra-c2012-16.4:{bad}  # rationale after a hash\n"
                   f"misra-c2012-17.2:{bad}:16 // rationale after slashes\n")
    left = {f.rule for f in run_cppcheck([bad], deviations=sup)}
    assert "16.4" not in left and "17.2" not in left and "15.1" in left, left


@pytest.fixture(scope="module")
def findings() -> list:
    """Every MISRA finding of both configurations, no deviation applied (one cppcheck run per
    configuration for the tests below)."""
    return run_all_configurations(deviations=None)


@needs_cppcheck
def test_cppcheck_takes_the_deviations_file_as_its_suppressions_list(tmp_path):
    """The real file parses (cppcheck fails on a malformed suppressions list) and suppresses
    what the Python matcher below says it does, on a planted finding."""
    bad = tmp_path / "bad.c"
    bad.write_text(BAD)
    assert {f.rule for f in run_cppcheck([bad], deviations=DEVIATIONS)} >= {"16.4", "17.2"}
    planted = Finding("16.4", str(bad), 7)
    assert deviated(planted, [(f"misra-c2012-16.4:{tmp_path}/*.c", "x")])
    assert not deviated(planted, [(f"misra-c2012-16.4:{bad}:8", "x")])


@needs_cppcheck
@pytest.mark.slow
def test_no_required_or_mandatory_misra_finding_outside_the_deviations(findings):
    lines = deviation_lines()
    bad = [str(f) for f in findings if f.category != "advisory" and not deviated(f, lines)]
    assert not bad, "\n".join(bad)


@needs_cppcheck
@pytest.mark.slow
def test_every_deviation_is_used(findings):
    """A deviation that suppresses nothing is stale: without the deviations file, each one
    matches a finding."""
    for line in deviation_lines():
        assert any(deviated(f, [line]) for f in findings), f"{line[0]}: suppresses nothing"


@needs_tidy
def test_clang_tidy_finds_a_planted_defect(tmp_path):
    bad = tmp_path / "bad.c"
    bad.write_text("#include <stdlib.h>\nint f(const char *s);\n"
                   "int f(const char *s) { return atoi(s); }\n")
    warnings = run_clang_tidy([bad], checks=TIDY_CHECKS)
    assert any("cert-err34-c" in w for w in warnings), warnings


@needs_tidy
def test_clang_tidy_bugprone_and_cert_are_clean_on_the_library():
    warnings = [w.replace(f"{ROOT}/", "") for w in run_clang_tidy(sources(), checks=TIDY_CHECKS)]
    assert not warnings, "\n".join(warnings)


def test_the_deviations_file_exists():
    assert DEVIATIONS.is_file()
