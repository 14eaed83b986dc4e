"""Hostile input and degenerate parameters (issue 14): one regression test per defect that lives
on the Python side, each named after its item.  Bad input gives one line on stderr and exit
status 2; a degenerate parameter set gets the same answer from every backend, the spectral
root count's, or an undefined quantity as null with a message.  Output files, full disks and
devices: tests/test_output_files.py; the property test: tests/test_degenerate_property.py; the
C runtime's part: tests/test_c_edge_cases.py."""

from __future__ import annotations

import dataclasses
import json
import math
import os
import subprocess
import sys
import time

import pytest

from derive import cache
from derive.analysis import analyze
from derive.models import DescriptionError, load
from derive.models import description as Dd
from derive.numeric.linear import unstable_root_count
from derive.numeric.rhs import model_functions
from derive.parameters import POINT_M

BACKENDS = ("python", "c", "casadi")
HOSTILE_SUMMARY = 'x */ __attribute__((constructor)) static void f(void) {} /* """\nimport os'
PAPER_TOML = (Dd.MODELS_DIR / "paper.toml").read_text()


def one_line_exit_2(code: int, out: str, err: str) -> bool:
    lines = err.strip().splitlines()
    return code == 2 and out == "" and len(lines) == 1 and lines[0].startswith("error: ") \
        and "Traceback" not in err


def spectral(p, tau, model="paper"):  # noqa: ANN001, ANN201
    return unstable_root_count(model_functions(model, p), tau)


def bookkeeping(r, tau):  # noqa: ANN001, ANN201 - a HopfAnalysis
    return r.unstable_roots_at_zero_delay + 2 * sum(x.direction for x in r.crossings
                                                    if x.tau < tau)


# -- 1. the summary (and every other field) reaches generated code only validated ---------

def test_item_01_hostile_summary_is_refused_and_never_rendered(monkeypatch):
    """A summary that would close a C comment or a Python docstring is refused when the
    description is read; a plain one is not copied into the generated files at all."""
    text = PAPER_TOML.replace('summary = "foot-pressure', 'summary = "x */ y /* z')
    with pytest.raises(DescriptionError, match="summary"):
        Dd.from_toml_text(text, "paper")
    bad = PAPER_TOML.replace("summary = \"foot-pressure feedback at tau, position and velocity "
                             "feedback at 2 tau (the paper)\"",
                             "summary = " + json.dumps(HOSTILE_SUMMARY))
    assert bad != PAPER_TOML
    with pytest.raises(DescriptionError, match="summary"):
        Dd.from_toml_text(bad, "paper")
    for summary in ('a """ b', "a \\ b", "a\nb", "x" * 201, "a /* b"):
        with pytest.raises(DescriptionError):
            dataclasses.replace(load("delays_1_1_1"), summary=summary)
    from derive.codegen import generate

    base = load("delays_1_1_1")
    marked = dataclasses.replace(base, summary="MARKER summary 4711 (plain text)")
    monkeypatch.setitem(cache._model_quantities, marked, cache.model_quantities(base))
    files = generate.model_files(marked)
    assert files == generate.model_files(base)  # the summary changes nothing
    assert not any("4711" in text for text in files.values())


# -- 3. names keep cache paths inside the cache folder (already fixed; see test_cache) -----

def test_item_03_model_name_cannot_leave_the_cache_folder():
    text = PAPER_TOML.replace('name = "paper"', 'name = "x/../../../somewhere/evil"')
    with pytest.raises(DescriptionError, match="C identifier"):
        Dd.from_toml_text(text, "evil")
    name = cache.safe_name("x/../../../somewhere/evil")
    assert "/" not in name and "." not in name


# -- 4. a damaged compiled library in the cache is rebuilt, never loaded -------------------

@pytest.fixture
def private_cache(tmp_path, monkeypatch):
    """A cache folder of its own holding this process's derivation entries (no derivation
    reruns), for tests that damage what the cache holds."""
    import shutil

    real = cache.cache_root()
    (tmp_path / "derivation").mkdir()
    for f in (real / "derivation").glob("model_delays_1_1_1_*.json"):
        shutil.copy(f, tmp_path / "derivation")
    monkeypatch.setenv("HOPF_BALANCE_CACHE", str(tmp_path))
    return tmp_path


@pytest.mark.parametrize("damage", ["empty", "truncated", "garbage"])
def test_item_04_damaged_library_is_rebuilt(private_cache, damage):
    from derive.backends import build
    from derive.backends.c import ModelLibrary

    desc = load("delays_1_1_1")
    lib = build.shared_library(desc)
    good = lib.read_bytes()
    data = {"empty": b"", "truncated": good[: len(good) // 3],
            "garbage": b"\x7fELF" + b"\0" * (len(good) - 4)}[damage]
    lib.write_bytes(data)
    again = build.shared_library(desc)
    assert again.read_bytes() == good  # rebuilt (the same sources, compiler and flags)
    st, n = ModelLibrary(desc, again).unstable_root_count(POINT_M, 0.1)
    assert st == 0 and n == 0


def test_item_04_incomplete_rendered_folder_is_rendered_again(private_cache):
    from derive.codegen import generate

    desc = load("delays_1_1_1")
    root = generate.model_folder(desc)
    c_file = root / "delays_1_1_1" / "delays_1_1_1.c"
    want = c_file.read_bytes()
    c_file.write_bytes(want[:8192])  # a truncated file, as a killed or full-disk write leaves
    assert generate.model_folder(desc) == root and c_file.read_bytes() == want


def test_item_04_cache_entries_without_the_expected_layout_are_rebuilt(tmp_path, monkeypatch):
    """Valid JSON without the expected layout ({}, a missing key, a wrong type) is discarded
    and rebuilt (test_cache covers planted code and the checksum)."""
    from test_cache import _build

    from derive.models.derivation import Quantity

    monkeypatch.setenv("HOPF_BALANCE_CACHE", str(tmp_path))
    sources = cache.derivation_sources()
    cache.cached("t", _build, sources, Quantity)
    (path,) = (tmp_path / "derivation").glob("t-*.json")
    for text in ("{}", '{"sha256": 1}', '{"quantities": {}}', "[]", "null", '"x"'):
        path.write_text(text)
        assert "f" in cache.cached("t", _build, sources, Quantity), text


# -- 5, 7, 8, 9: degenerate parameters, every backend against the spectral count -----------

DEGENERATE = {
    "item_05_F_zero": (POINT_M.replace(F=0.0), (0.12, 0.13, 0.5)),
    "item_07_D_zero": (POINT_M.replace(D=0.0), (0.001, 0.1)),
    "item_08_kf_tiny": (POINT_M.replace(kf=0.001), (0.12, 0.16, 0.5)),
    "item_09_D_denormal": (POINT_M.replace(D=5e-324), (0.1, 1.0)),
    "item_09_D_1e-300": (POINT_M.replace(D=1e-300), (0.1, 1.0)),
}


@pytest.mark.parametrize("backend", ["python", "casadi", "c"])
def test_item_09_tiny_D_counts_the_pair_at_zero_delay(backend):
    p = POINT_M.replace(D=5e-324)
    r = analyze(p, 1.0, backend=backend)
    assert spectral(p, 0.1) == 2
    assert r.unstable_roots_at_zero_delay == 2 and r.tau_c is None and r.crossings == []


@pytest.mark.parametrize("case", sorted(DEGENERATE))
def test_degenerate_parameters_agree_with_the_spectral_count(case):
    """Items 5, 7, 8, 9: every backend's zero-delay count and crossings give, at delays
    between the crossings, the spectral method's number of unstable roots, and the backends
    agree on tau_c; the C backend is compared where the runtime is not known to differ."""
    p, taus = DEGENERATE[case]
    backends = ("python", "casadi") if case == "item_09_D_denormal" else BACKENDS
    results = {b: analyze(p, 1.0, backend=b) for b in backends}
    for tau in taus:
        want = spectral(p, tau)
        got = {b: bookkeeping(r, tau) for b, r in results.items()}
        assert set(got.values()) == {want}, (case, tau, want, got)
    first = {b: r.tau_c for b, r in results.items()}
    ref = first["python"]
    assert all((t is None) == (ref is None) for t in first.values()), first
    if ref is not None:
        assert all(abs(t / ref - 1) <= 1e-12 for t in first.values()), first


def test_item_08_crossings_are_not_repeated():
    """F k_f r_0 = 0 makes the frequency polynomial a perfect square: its double roots must
    give each crossing once."""
    for p in (POINT_M.replace(F=0.0), POINT_M.replace(kf=0.001), POINT_M.replace(kt=1e-9)):
        for backend in BACKENDS:
            xs = analyze(p, 3.0, backend=backend).crossings
            keys = [(round(x.tau, 9), round(x.omega, 9)) for x in xs]
            assert len(keys) == len(set(keys)), (p, backend, keys)


@pytest.mark.parametrize("backend", BACKENDS)
def test_item_09_undefined_hopf_coefficients_are_null_with_a_message(backend, cli):
    """D = 1e-300: the first crossing is at tau_c = 4.5e-302 s, where gamma and Delta
    overflow; they are reported as undefined, never Re Delta = 0 'subcritical'."""
    r = analyze(POINT_M.replace(D=1e-300), 1.0, backend=backend)
    assert r.tau_c is not None and 0 < r.tau_c < 1e-300
    assert r.criticality is None and r.delta is None and r.amplitude_coefficient is None
    assert "not finite" in r.message and "criticality undefined" in r.message
    code, out, err = cli("analyze", "--D", "1e-300", "--backend", backend, "--json")
    data = json.loads(out)
    assert code == 0 and data["criticality"] is None and data["re_delta"] is None, err


def test_item_09_zero_re_delta_is_not_called_subcritical(monkeypatch):
    from derive.analysis import HopfCoefficients
    from derive.backends import get_backend

    be = get_backend("python", load("paper"))
    monkeypatch.setattr(type(be), "hopf_coefficients",
                        lambda self, *a: HopfCoefficients(2.3 + 3j, 0j, 2.3 + 3j, 0j))
    r = analyze(POINT_M, 1.0)
    assert r.tau_c is not None and r.criticality is None and "Re Delta = 0" in r.message


# -- 11. the static boundary: stability at zero delay is undefined, not 'false' with 0 -----

@pytest.mark.parametrize("backend", BACKENDS)
def test_item_11_static_boundary_reports_undefined_stability(backend, cli):
    code, out, _ = cli("analyze", "--kf", "0", "--json", "--backend", backend)
    data = json.loads(out)
    assert code == 0 and data["on_static_boundary"] is True
    assert data["stable_at_zero_delay"] is None and data["tau_c"] is None
    assert "lambda = 0 is a root" in data["message"] and "undefined" in data["message"]
    code, out, _ = cli("analyze", "--kf", "0", "--backend", backend)
    assert code == 0 and "stable at zero delay: undefined" in out


# -- 12. JSON is standard: no Infinity or NaN ---------------------------------------------

def test_item_12_chart_json_has_no_infinity_or_nan(cli):
    code, out, err = cli("chart", "pd", "--JA", "1e-308", "--format", "json",
                         "--resolution", "2")
    assert code == 0, err
    data = json.loads(out, parse_constant=lambda c: pytest.fail(f"non-standard JSON {c}"))
    assert data["static_boundary_P"] is None and "not finite" in data["message"]
    assert data["unstable_roots"] == [[None, None], [None, None]]
    assert "warning:" in err


# -- 14. every loop over crossings has a cap in every backend -------------------------------

@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("args", [["--P", "1e12"], ["--D", "1e6"], ["--tau-max", "1e6"],
                                  ["--tau-max", "1e308"]])
def test_item_14_too_many_crossings_are_refused_quickly(cli, backend, args):
    start = time.perf_counter()
    code, out, err = cli("analyze", "--backend", backend, *args)
    assert one_line_exit_2(code, out, err) and "crossings" in err, err
    assert time.perf_counter() - start < 3  # the walk is not run: 9 s before (casadi)


def test_item_14_a_35_digit_parameter_in_a_config_is_refused(cli, tmp_path):
    f = tmp_path / "p.toml"
    f.write_text("P = 12345678901234567890123456789012345\n")
    code, out, err = cli("analyze", "--config", str(f))
    assert one_line_exit_2(code, out, err) and "crossings" in err
    code, out, err = cli("crossings", "--tau-max", "1e6")
    assert one_line_exit_2(code, out, err)
    code, out, err = cli("chart", "kf-tau", "--tau-max", "1e6", "--points", "2")
    assert one_line_exit_2(code, out, err)


# -- 16, 17, 18: strict model and config files, with limits before parsing -----------------

def _model_file(tmp_path, text, name="m"):  # noqa: ANN001, ANN202
    f = tmp_path / f"{name}.toml"
    f.write_text(text)
    return str(f)


BAD_MODELS = {
    "no_parameters_and_a_bad_name": PAPER_TOML.split("[parameters]")[0].replace(
        'name = "paper"', 'name = "x-y"'),
    "model_is_a_string": 'model = "x"\n' + PAPER_TOML.split("[model]")[1].split("\n", 4)[4],
    "model_is_an_array": 'model = [1]\n' + PAPER_TOML.split("[model]")[1].split("\n", 4)[4],
    "deep_array": "x = " + "[" * 5000 + "]" * 5000 + "\n" + PAPER_TOML,
    "deep_inline_table": "x = " + "{a = " * 3000 + "1" + "}" * 3000 + "\n" + PAPER_TOML,
    "long_dotted_key": PAPER_TOML + "\n[parameters2]\n" + "a" + ".a" * 200 + " = 1\n",
    "huge": PAPER_TOML + "# " + "x" * 400_000 + "\n",
    "unknown_table": PAPER_TOML + "\n[extra]\nx = 1\n",
    "unknown_model_key": PAPER_TOML.replace("[model]", "[model]\ncolour = 'red'"),
    "channel_signal_not_a_string": PAPER_TOML.replace('signal = "foot"', "signal = [1]"),
    "channel_extra_key": PAPER_TOML.replace('signal = "foot"', 'signal = "foot"\ngain = 2'),
    "name_not_a_string": PAPER_TOML.replace('name = "paper"', "name = 12"),
    "not_utf8": None,
}


@pytest.mark.parametrize("case", sorted(BAD_MODELS))
def test_items_16_17_bad_model_files_one_line_exit_2(cli, tmp_path, case):
    text = BAD_MODELS[case]
    if text is None:
        f = tmp_path / "m.toml"
        f.write_bytes(PAPER_TOML.encode() + b"\n# \xff\xfe\n")
        path = str(f)
    else:
        path = _model_file(tmp_path, text)
    start = time.perf_counter()
    code, out, err = cli("analyze", "--model", path)
    assert one_line_exit_2(code, out, err), (case, err[-400:])
    assert time.perf_counter() - start < 5, case  # refused before any derivation


def test_a_description_without_foot_feedback_derives(cli, tmp_path):
    """No foot channel, so no F among the parameters: the derivation's numerical tests of the
    resultant's factors needed F (a KeyError traceback before)."""
    path = tmp_path / "nofoot.toml"
    path.write_text('[model]\nname = "nofoot"\nsaturation = "tanh"\n\n'
                    '[[channels]]\nsignal = "position"\ndelay = 2\n\n'
                    '[[channels]]\nsignal = "velocity"\ndelay = 2\n')
    code, out, err = cli("analyze", "--model", str(path), "--json")
    assert code == 0 and "Traceback" not in err, err[-2000:]
    data = json.loads(out)
    assert data["tau_c"] is not None and math.isfinite(data["tau_c"]) and data["tau_c"] > 0


def test_item_16_missing_parameters_take_point_m(cli, tmp_path):
    """A description without [parameters], or with only some, takes point M's values for the
    rest (as the README says), so its derivation has a value for every parameter: the
    paper's description without its (point M) parameters is the paper's description."""
    no_table = PAPER_TOML.split("[parameters]")[0]
    assert Dd.load(_model_file(tmp_path, no_table, "a")) == load("paper")
    some = no_table + "[parameters]\nkf = 1000.0\nP = 12.0\n"
    desc = Dd.load(_model_file(tmp_path, some, "b"))
    assert desc.default_values() == {**POINT_M.as_dict(), "kf": 1000.0, "P": 12.0}
    code, out, err = cli("analyze", "--model", _model_file(tmp_path, no_table, "c"), "--json")
    assert code == 0 and json.loads(out)["tau_c"] == analyze(POINT_M).tau_c, err


BAD_CONFIGS = {
    "top_level_key_beside_parameters": "P = 12\n[parameters]\nD = 3\n",
    "unknown_table": "[parameters]\nD = 3\n[foo]\nx = 1\n",
    "unknown_key": "Q = 3\n",
    "deep_array": "x = " + "[" * 5000 + "]" * 5000 + "\n",
    "long_dotted_key": "a" + ".a" * 200_000 + " = 1\n",
    "not_a_number": "P = '12'\n",
    "boolean": "P = true\n",
    "too_large_integer": "P = " + "9" * 400 + "\n",
    "parameters_not_a_table": "parameters = 3\n",
}


@pytest.mark.parametrize("case", sorted(BAD_CONFIGS))
def test_items_17_18_bad_config_files_one_line_exit_2(cli, tmp_path, case):
    f = tmp_path / "c.toml"
    f.write_text(BAD_CONFIGS[case])
    start = time.perf_counter()
    code, out, err = cli("analyze", "--config", str(f))
    assert one_line_exit_2(code, out, err), (case, err[-400:])
    assert time.perf_counter() - start < 5, case


def test_item_17_unbounded_config_is_not_read_to_the_end(cli, tmp_path):
    """A FIFO that never ends (as --config /dev/zero): at most 16 KiB are read."""
    import threading

    fifo = tmp_path / "endless.toml"
    os.mkfifo(fifo)
    stop = threading.Event()

    def feed():  # noqa: ANN202
        try:
            with open(fifo, "wb") as fh:
                while not stop.is_set():
                    fh.write(b"\0" * 65536)
        except OSError:
            pass

    t = threading.Thread(target=feed, daemon=True)
    t.start()
    try:
        code, out, err = cli("analyze", "--config", str(fifo))
    finally:
        stop.set()
    assert one_line_exit_2(code, out, err) and "larger than" in err


def test_item_18_empty_config_path_is_refused(cli):
    code, out, err = cli("analyze", "--config", "")
    assert one_line_exit_2(code, out, err) and "empty" in err


# -- 19. chart ranges outside the gains' domain -------------------------------------------

@pytest.mark.parametrize("args", [["pd", "--P-range=-5,5"], ["pd", "--D-range=-1,3"],
                                  ["kf-tau", "--range=-100,100"], ["F-tau", "--range=-1,1"]])
def test_item_19_negative_chart_ranges_are_refused(cli, args):
    code, out, err = cli("chart", *args, "--resolution", "3", "--points", "3")
    assert one_line_exit_2(code, out, err), err


def test_item_19_failed_grid_points_are_null_not_minus_one(cli):
    """A grid point the C cannot count (here: a delay with more than 10^5 crossings below
    it) is empty in CSV and null in JSON, with a warning; never a count of -1."""
    code, out, err = cli("chart", "pd", "--tau", "5e9", "--resolution", "2")
    rows = out.splitlines()[1:]
    assert code == 0 and rows and all(not r.endswith(",-1") for r in rows), out
    assert any(r.endswith(",") for r in rows) and "warning:" in err


# -- 20. a model name that is a C or POSIX header name -----------------------------------

@pytest.mark.parametrize("name", ["math", "Math", "stdio", "string", "unistd", "pthread",
                                  "time", "errno", "_Bool"])
def test_item_20_header_names_are_refused(name):
    with pytest.raises(DescriptionError, match="header name"):
        dataclasses.replace(load("paper"), name=name)


# -- 21. numbers in ASCII only, no abbreviated flags, killed builds leave nothing ---------

@pytest.mark.parametrize("value", ["１０", "1_0", "١٠", "10\u00a0", "0x10", "1e", "--",
                                   "infinity", "nan", "1e400"])
def test_item_21_numbers_are_plain_ascii_decimals(cli, value):
    code, out, err = cli("analyze", f"--P={value}")
    assert one_line_exit_2(code, out, err), (value, err)


@pytest.mark.parametrize("args", [["roots", "--tau", "0.1", "--count", "１０"],
                                  ["roots", "--tau", "0.1", "--count", "1_0"],
                                  ["continue", "--intervals", "٤٠"],
                                  ["chart", "pd", "--resolution", "１０"]])
def test_item_21_whole_numbers_are_plain_ascii_digits(cli, args):
    """Every integer flag (roots, continue, chart) goes through one parser, as the real-valued
    ones do: int() alone takes full-width and Arabic-Indic digits and underscores."""
    code, out, err = cli(*args)
    assert one_line_exit_2(code, out, err), (args, err)


@pytest.mark.parametrize("args", [["analyze", "--ta", "2"], ["analyze", "--js"],
                                  ["chart", "pd", "--res", "3"], ["roots", "--ta", "0.1"]])
def test_item_21_abbreviated_flags_are_refused(cli, args):
    code, out, err = cli(*args)
    assert one_line_exit_2(code, out, err), err


def test_item_21_a_killed_build_leaves_no_folder(private_cache, monkeypatch):
    """A build interrupted mid-way removes its work folder; one left by a killed process
    (its pid gone) is removed by the next build."""
    from derive.backends import build

    desc = load("delays_1_1_1")
    build.model_folder(desc)  # rendered first: only the compiler is interrupted below
    c_dir = private_cache / "c"
    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"],
                          capture_output=True, text=True, check=True).stdout.strip()
    (c_dir / f".work-{dead}-left").mkdir(parents=True)
    real_run = subprocess.run

    def interrupted(*args, **kwargs):  # noqa: ANN002, ANN003, ANN202
        raise KeyboardInterrupt

    monkeypatch.setattr(build.subprocess, "run", interrupted)
    with pytest.raises(KeyboardInterrupt):
        build.shared_library(desc)
    assert list(c_dir.iterdir()) == []  # neither the work folder nor c/<hash>
    monkeypatch.setattr(build.subprocess, "run", real_run)
    assert build.shared_library(desc).is_file()


# -- 13. continuation --

def test_item_13_period_max_below_any_period_is_refused_or_after_tau_c(cli):
    code, out, err = cli("continue", "--period-max", "1e-300", "--json")
    if code == 2:
        assert one_line_exit_2(code, out, err)
        return
    data = json.loads(out)
    assert code == 0 and data["end"]["tau_blowup"] is None \
        or data["end"]["tau_blowup"] >= data["hopf"]["tau_c"], data["end"]


def test_item_13_an_under_resolved_mesh_is_refused_or_said(cli):
    code, out, err = cli("continue", "--intervals", "2", "--degree", "1")
    assert one_line_exit_2(code, out, err) or "under-resolved" in out, out[-500:]
