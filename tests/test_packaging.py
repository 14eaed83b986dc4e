"""The distribution: a wheel of the project, installed into a fresh environment outside the
repository, renders and compiles code and runs the C backend from another folder, with an empty
cache (the templates, the model descriptions, the runtime and the audit's reference are package
data; nothing is found through the source tree)."""

import json
import os
import shutil
import subprocess
import sys
import sysconfig
import zipfile
from pathlib import Path

import pytest

from derive.backends.build import STRICT_FLAGS, compiler

ROOT = Path(__file__).resolve().parents[1]

pytestmark = [pytest.mark.slow,
              pytest.mark.skipif(shutil.which(compiler()) is None, reason="no C compiler")]


def _run(cmd, **kw):
    res = subprocess.run(cmd, capture_output=True, text=True, timeout=900, **kw)
    assert res.returncode == 0, f"{' '.join(map(str, cmd))}\n{res.stdout}\n{res.stderr}"
    return res


@pytest.fixture(scope="module")
def installed(tmp_path_factory) -> tuple[Path, dict[str, str], Path]:
    """(the fresh environment's bin folder, the environment to run it in, a work folder)."""
    tmp = tmp_path_factory.mktemp("wheel")
    dist = tmp / "dist"
    _run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q",
          str(ROOT), "-w", str(dist)])
    (wheel,) = dist.glob("hopf_balance-*.whl")
    names = zipfile.ZipFile(wheel).namelist()
    for data in ("derive/models/paper.toml", "derive/codegen/templates/model/MODEL.c.jinja",
                 "derive/codegen/runtime/hb_runtime.c",
                 "derive/paper/reference/ddebiftool_point_M.json"):
        assert data in names, data
    venv = tmp / "venv"
    _run([sys.executable, "-m", "venv", "--without-pip", str(venv)])
    python = venv / "bin" / "python"
    _run([sys.executable, "-m", "pip", "--python", str(python), "install", "--no-deps", "-q",
          str(wheel)])
    # the dependencies (numpy, sympy, casadi, ...) come from this environment's site-packages,
    # added as a plain path: its .pth files (the editable install of the repository) are not
    # processed, so the package is imported from the wheel
    site = Path(_run([str(python), "-c", "import sysconfig; print(sysconfig.get_paths()"
                      "['purelib'])"]).stdout.strip())
    (site / "dependencies.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    work = tmp / "elsewhere"
    work.mkdir()
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
    env["HOPF_BALANCE_CACHE"] = str(tmp / "cache")  # empty: everything derived and built anew
    where = _run([str(python), "-c", "import derive; print(derive.__file__)"], cwd=work,
                 env=env).stdout.strip()
    assert Path(where).is_relative_to(venv) and not Path(where).is_relative_to(ROOT), where
    return venv / "bin", env, work


def test_analyze_from_the_installed_wheel(installed, ddebiftool_reference):
    bin_dir, env, work = installed
    res = _run([str(bin_dir / "hopf-balance"), "analyze", "--json"], cwd=work, env=env)
    out = json.loads(res.stdout)
    assert out["model"] == "paper" and out["criticality"] == "supercritical"
    assert abs(out["tau_c"] / ddebiftool_reference["hopf"]["tau_c"] - 1) < 6e-7
    res = _run([str(bin_dir / "hopfbal"), "analyze", "--backend", "c", "--json"], cwd=work,
               env=env)
    c = json.loads(res.stdout)
    assert c["backend"] == "c"
    for key in ("tau_c", "omega_c", "re_gamma", "re_delta", "re_delta_direct"):
        assert abs(c[key] - out[key]) <= 1e-13 * abs(out[key]), key  # measured <= 1e-15


def test_derive_a_model_and_compile_it_outside_the_repo(installed, tmp_path):
    bin_dir, env, work = installed
    out = tmp_path / "out"
    out.mkdir()
    _run([str(bin_dir / "hopf-balance"), "derive", "--model", "paper", "--output", str(out)],
         cwd=work, env=env)
    assert sorted(p.name for p in out.iterdir()) == ["paper", "runtime"]
    main = tmp_path / "main.c"
    main.write_text('#include "paper.h"\nint main(void)\n{\n    paper_params p = {471.0, 600.0, '
                    '1.0, 60.0, 500.0, 0.0083, 10.0, 3.0, 15.0};\n    paper_hopf_result h;\n'
                    '    return paper_hopf_point(&p, 1.0, &h) == HB_OK && h.tau_c > 0.1127 '
                    '&& h.tau_c < 0.1128 ? 0 : 1;\n}\n')
    exe = tmp_path / "main"
    res = _run([compiler(), *STRICT_FLAGS, f"-I{out / 'paper'}", f"-I{out / 'runtime'}",
                str(main), str(out / "paper" / "paper.c"), str(out / "runtime" / "hb_runtime.c"),
                "-o", str(exe), "-lm"])
    assert res.stderr == ""
    _run([str(exe)])
