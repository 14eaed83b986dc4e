"""Output files, devices, full and read-only disks (issue 14, items 2, 15 and the file mode of
21), tried in a private mount namespace: ``unshare -m`` mounts small tmpfs folders inside this
test's own temporary folder and makes the device nodes there (mknod null and full), so
nothing touches the machine's /dev or any file the test did not make.  One driver process
runs every case in-process (``derive.cli.main``) and reports what it saw as JSON."""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from derive import cache

pytestmark = pytest.mark.skipif(
    os.geteuid() != 0 or shutil.which("unshare") is None or shutil.which("mount") is None,
    reason="needs root and unshare(1) for a private mount namespace")

SETUP = r"""
set -e
B="$1"
mount -t tmpfs -o size=1m tmpfs "$B/m"
mknod "$B/m/null" c 1 3
mknod "$B/m/full" c 1 7
mkfifo "$B/m/fifo"
mkdir "$B/m/ro" "$B/m/small" "$B/m/small2" "$B/m/home"
mount -t tmpfs -o size=64k tmpfs "$B/m/small"
mount -t tmpfs -o size=16k tmpfs "$B/m/small2"
mkdir -p "$B/m/home/.cache/hopf-balance/derivation"
cp "$B"/entry/*.json "$B/m/home/.cache/hopf-balance/derivation/"
mount --bind "$B/m/home" "$B/m/home"
mount -o remount,bind,ro "$B/m/home"
mount -t tmpfs -o size=64k,ro tmpfs "$B/m/ro"
exec "$2" "$B/driver.py" "$B"
"""

DRIVER = r'''
import contextlib, io, json, os, stat, sys, threading
from pathlib import Path

B = Path(sys.argv[1])
M = B / "m"
results = {}


def kind(path):
    try:
        st = os.lstat(path)
    except FileNotFoundError:
        return "missing"
    return ("link" if stat.S_ISLNK(st.st_mode) else "chr" if stat.S_ISCHR(st.st_mode)
            else "fifo" if stat.S_ISFIFO(st.st_mode) else "file" if stat.S_ISREG(st.st_mode)
            else "other")


def run(name, *args, stdout=None):
    import time
    from derive.cli import main
    start = time.perf_counter()
    err = io.StringIO()
    out = stdout if stdout is not None else io.StringIO()
    old = sys.stdout
    sys.stdout = out
    try:
        with contextlib.redirect_stderr(err):
            try:
                code = main(list(args))
            except SystemExit as exc:
                code = exc.code
    finally:
        sys.stdout = old
    results[name] = {"code": code, "err": err.getvalue(),
                     "out": out.getvalue() if isinstance(out, io.StringIO) else "",
                     "seconds": round(time.perf_counter() - start, 2)}
    return results[name]


# the C backend with a read-only HOME (its cache): built in a private temporary folder
os.environ.pop("HOPF_BALANCE_CACHE", None)
os.environ.pop("XDG_CACHE_HOME", None)
os.environ["HOME"] = str(M / "home")
run("c_backend_read_only_home", "analyze", "--backend", "c", "--json")

CHART = ("chart", "pd", "--resolution", "3")
run("device_null", *CHART, "--output", str(M / "null"))
results["device_null"]["kind"] = kind(M / "null")
run("device_full", *CHART, "--output", str(M / "full"))
results["device_full"]["kind"] = kind(M / "full")

target = M / "target.csv"
target.write_text("old\n")
os.chmod(target, 0o640)
os.symlink(target, M / "link")
run("symlink", *CHART, "--output", str(M / "link"))
results["symlink"].update(kind=kind(M / "link"), text=target.read_text(),
                          mode=oct(stat.S_IMODE(os.stat(target).st_mode)))
os.symlink(M / "new.csv", M / "dangling")
os.umask(0o027)
run("dangling_symlink", *CHART, "--output", str(M / "dangling"))
results["dangling_symlink"].update(kind=kind(M / "dangling"), new=kind(M / "new.csv"),
                                   mode=oct(stat.S_IMODE(os.stat(M / "new.csv").st_mode)))
os.umask(0o022)
run("fresh_file", *CHART, "--output", str(M / "fresh.csv"))
results["fresh_file"]["mode"] = oct(stat.S_IMODE(os.stat(M / "fresh.csv").st_mode))

received = []
reader = threading.Thread(target=lambda: received.append(open(M / "fifo", "rb").read()))
reader.start()
run("fifo", *CHART, "--output", str(M / "fifo"))
reader.join(30)
results["fifo"].update(kind=kind(M / "fifo"), received=received[0].decode()[:40])

run("read_only_folder", *CHART, "--output", str(M / "ro" / "out.csv"))
results["read_only_folder"]["left"] = sorted(os.listdir(M / "ro"))
run("full_disk", "chart", "pd", "--resolution", "200", "--output",
    str(M / "small" / "out.csv"))
results["full_disk"]["left"] = sorted(os.listdir(M / "small"))
with open(M / "full", "w") as full_stdout:
    run("stdout_full_device", "chart", "pd", "--resolution", "200", stdout=full_stdout)

import derive.paper.audit as audit
audit.build_report = lambda reference: "# audit\n"
run("audit_full_device", "audit", "--output", str(M / "full"))
results["audit_full_device"]["kind"] = kind(M / "full")
run("audit_symlink", "audit", "--output", str(M / "link"))
results["audit_symlink"].update(kind=kind(M / "link"), text=target.read_text())

run("derive_read_only", "derive", "--model", "paper", "--output", str(M / "ro"))
run("derive_full_disk", "derive", "--model", "paper", "--output", str(M / "small2"))
from derive.codegen.generate import model_files, runtime_files
want = {**runtime_files(), **model_files(__import__("derive.models").models.load("paper"))}
files = [p for p in (M / "small2").rglob("*") if p.is_file()]
results["derive_full_disk"]["partial"] = sorted(
    str(p.relative_to(M / "small2")) for p in files
    if want.get(str(p.relative_to(M / "small2"))) != p.read_text(errors="replace"))

(B / "results.json").write_text(json.dumps(results))
'''


@pytest.fixture(scope="module")
def results(tmp_path_factory) -> dict:
    base = tmp_path_factory.mktemp("outputs")
    (base / "m").mkdir()
    import re

    import sympy as sp

    from derive.cache import model_quantities
    from derive.models import load

    model_quantities(load("paper"))  # the current entry exists (written if it did not)
    # the entry of these sources (another checkout sharing the cache may have written newer
    # entries of other sources)
    key = cache.files_key(cache.derivation_sources(), sp.__version__, cache._FORMAT)
    entries = sorted((p for p in (cache.cache_root() / "derivation").glob("model_paper_*.json")
                      if re.fullmatch(rf"model_paper_[0-9a-f]{{16}}-{key}\.json", p.name)),
                     key=lambda p: p.stat().st_mtime)
    if not entries:
        pytest.skip("no derivation cache entry of the paper's model to copy")
    (base / "entry").mkdir()
    shutil.copy(entries[-1], base / "entry" / entries[-1].name)
    (base / "driver.py").write_text(textwrap.dedent(DRIVER))
    env = {k: v for k, v in os.environ.items()}
    env["PYTHONPATH"] = os.pathsep.join([str(Path(__file__).resolve().parents[1]),
                                         *filter(None, [env.get("PYTHONPATH")])])
    res = subprocess.run(["unshare", "-m", "--propagation", "private", "sh", "-c", SETUP,
                          "setup", str(base), sys.executable], capture_output=True, text=True,
                         timeout=600, env=env)
    if res.returncode != 0 and "mount" in res.stderr and not (base / "results.json").exists():
        pytest.skip(f"no private mount namespace here: {res.stderr.strip()[:200]}")
    assert res.returncode == 0, res.stdout[-2000:] + res.stderr[-4000:]
    out = json.loads((base / "results.json").read_text())
    return out


def one_line_exit_2(r: dict) -> bool:
    """Exit 2 and one error line on stderr, no traceback (``derive``'s progress lines, one per
    model derived before the failure, "[i/n] name: ...", are not part of the error)."""
    lines = [ln for ln in r["err"].strip().splitlines()
             if not re.match(r"\[\d+/\d+\] ", ln)]
    return r["code"] == 2 and len(lines) == 1 and lines[0].startswith("error: ") \
        and "Traceback" not in r["err"]


def test_item_02_a_device_is_written_through_not_replaced(results):
    r = results["device_null"]
    assert r["code"] == 0 and r["kind"] == "chr", r
    r = results["device_full"]
    assert one_line_exit_2(r) and "No space left" in r["err"] and r["kind"] == "chr", r


def test_item_02_a_symlink_is_followed_and_kept(results):
    r = results["symlink"]
    assert r["code"] == 0 and r["kind"] == "link", r
    assert r["text"].startswith("P,D,unstable_roots\n") and r["mode"] == "0o640", r
    r = results["dangling_symlink"]
    assert r["code"] == 0 and r["kind"] == "link" and r["new"] == "file", r


def test_item_02_a_fifo_is_written_through(results):
    r = results["fifo"]
    assert r["code"] == 0 and r["kind"] == "fifo", r
    assert r["received"].startswith("P,D,unstable_roots"), r


def test_item_02_audit_writes_the_same_way(results):
    r = results["audit_full_device"]
    assert one_line_exit_2(r) and r["kind"] == "chr", r
    r = results["audit_symlink"]
    assert r["code"] == 0 and r["kind"] == "link" and r["text"] == "# audit\n", r


@pytest.mark.parametrize("case", ["read_only_folder", "full_disk"])
def test_item_15_disk_errors_are_one_line_and_leave_nothing(results, case):
    r = results[case]
    assert one_line_exit_2(r), r
    assert r["left"] == [], r  # no partial output, no temporary file


def test_item_15_stdout_on_a_full_device(results):
    r = results["stdout_full_device"]
    assert one_line_exit_2(r) and "No space left" in r["err"], r


def test_item_15_derive_into_a_read_only_or_full_folder(results):
    assert one_line_exit_2(results["derive_read_only"]), results["derive_read_only"]
    r = results["derive_full_disk"]
    assert one_line_exit_2(r), r
    assert r["partial"] == [], r  # every file there is complete (no truncated header)


def test_item_15_c_backend_with_a_read_only_home(results):
    r = results["c_backend_read_only_home"]
    assert r["code"] == 0, r
    data = json.loads(r["out"])
    assert data["backend"] == "c" and abs(data["tau_c"] - 0.1127863905) < 1e-9


def test_item_21_new_files_get_the_umask_mode(results):
    assert results["fresh_file"]["mode"] == "0o644", results["fresh_file"]
    assert results["dangling_symlink"]["mode"] == "0o640", results["dangling_symlink"]
