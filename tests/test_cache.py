"""The on-disk derivation cache gives back exactly the derived expressions, ignores entries it
cannot read, and keeps every file inside its folder."""

import pytest
import sympy as sp

from derive import cache
from derive.models import load
from derive.models.derivation import Quantity


def _build():
    x = sp.Symbol("x", real=True)
    return {"f": Quantity(sp.sin(x) / (1 + x**2), (x,), "(0)", "a test expression")}


def test_round_trip(tmp_path, monkeypatch):
    monkeypatch.setenv("HOPF_BALANCE_CACHE", str(tmp_path))
    monkeypatch.delenv("DERIVE_NO_CACHE", raising=False)
    sources = cache.derivation_sources()
    first = cache.cached("test", _build, sources, Quantity)  # computes and writes
    files = list((tmp_path / "derivation").glob("test-*.json"))
    assert len(files) == 1
    calls = []
    loaded = cache.cached("test", lambda: calls.append(1) or _build(), sources, Quantity)
    assert calls == []  # read, not rebuilt
    assert set(loaded) == set(first) == {"f"}
    assert sp.srepr(loaded["f"].expr) == sp.srepr(first["f"].expr)
    assert loaded["f"].args == first["f"].args


@pytest.mark.slow
def test_model_derivation_round_trip(tmp_path, monkeypatch):
    """A whole model's derivation survives the JSON (srepr) round trip unchanged."""
    from derive.models import derivation

    monkeypatch.setenv("HOPF_BALANCE_CACHE", str(tmp_path))
    monkeypatch.delenv("DERIVE_NO_CACHE", raising=False)
    desc = load("delays_1_1_1")
    fresh = cache.model_quantities(desc)  # this process's
    saved = cache._model_quantities.pop(desc)
    try:
        written = cache.model_quantities(desc)  # computed into the empty cache and written
        cache._model_quantities.pop(desc)

        def refuse(_):  # noqa: ANN001, ANN202
            raise AssertionError("the derivation ran instead of the cache being read")

        monkeypatch.setattr(derivation, "quantities", refuse)
        again = cache.model_quantities(desc)  # read back
    finally:
        cache._model_quantities[desc] = saved
    assert len(list((tmp_path / "derivation").glob("model_delays_1_1_1_*.json"))) == 1
    assert set(again) == set(written) == set(fresh)
    assert all(sp.srepr(again[k].expr) == sp.srepr(fresh[k].expr) for k in fresh)
    assert all(again[k].args == fresh[k].args for k in fresh)


def test_corrupt_or_incomplete_entries_are_rebuilt(tmp_path, monkeypatch):
    monkeypatch.setenv("HOPF_BALANCE_CACHE", str(tmp_path))
    sources = cache.derivation_sources()
    cache.cached("test", _build, sources, Quantity)
    (path,) = (tmp_path / "derivation").glob("test-*.json")
    for text in ("{not json", "{}", '{"f": {"expr": "x"}}', ""):
        path.write_text(text)
        assert "f" in cache.cached("test", _build, sources, Quantity), text


def test_planted_code_is_not_run(tmp_path, monkeypatch):
    """An entry is parsed from an allow-list of SymPy constructors, never evaluated."""
    import json

    monkeypatch.setenv("HOPF_BALANCE_CACHE", str(tmp_path))
    sources = cache.derivation_sources()
    cache.cached("test", _build, sources, Quantity)
    (path,) = (tmp_path / "derivation").glob("test-*.json")
    marker = tmp_path / "ran"
    payload = f"__import__('pathlib').Path({str(marker)!r}).write_text('x')"
    body = {"f": {"expr": payload, "args": [], "equation": "", "description": ""}}
    text = json.dumps(body, indent=0, sort_keys=True)
    import hashlib

    path.write_text(json.dumps({"sha256": hashlib.sha256(text.encode()).hexdigest(),
                                "quantities": body}))
    got = cache.cached("test", _build, sources, Quantity)
    assert not marker.exists()
    assert sp.srepr(got["f"].expr) == sp.srepr(_build()["f"].expr)


def test_names_stay_inside_the_cache_folder(tmp_path, monkeypatch):
    root = tmp_path / "cache"
    monkeypatch.setenv("HOPF_BALANCE_CACHE", str(root))
    cache.cached("x/../../../evil", _build, cache.derivation_sources(), Quantity)
    written = [p for p in tmp_path.rglob("*") if p.is_file()]
    assert written and all(root / "derivation" in p.parents for p in written), written


def test_rendered_code_follows_the_templates_and_the_runtime(tmp_path, monkeypatch):
    """A user model's rendered C lives in the cache under a key of its description and of
    everything the rendering reads: an edit of a template or of the runtime gives a new
    folder, never the stale one."""
    import pathlib

    from derive.codegen import generate
    from derive.codegen.render import TEMPLATE_DIR

    monkeypatch.setenv("HOPF_BALANCE_CACHE", str(tmp_path))
    desc = load("delays_1_1_1")
    prefix = generate.c_prefix(desc)
    rendered: list[int] = []

    def files(_desc):  # stands in for the derivation and rendering, counts the renders
        rendered.append(1)
        return {f"{prefix}/{prefix}_casadi.py": f"# render {len(rendered)}\n"}

    monkeypatch.setattr(generate, "model_files", files)
    monkeypatch.setattr(generate, "runtime_files", dict)
    first = generate.model_folder(desc)
    assert generate.model_folder(desc) == first and len(rendered) == 1  # reused

    real_read = pathlib.Path.read_bytes
    for edited in (TEMPLATE_DIR / "model" / "MODEL.c.jinja",
                   generate.RUNTIME_DIR / "hb_runtime.c"):
        assert edited.is_file()

        def read(path, _edited=edited):
            data = real_read(path)
            return data + b"/* edited */" if path == _edited else data

        monkeypatch.setattr(pathlib.Path, "read_bytes", read)
        again = generate.model_folder(desc)
        monkeypatch.setattr(pathlib.Path, "read_bytes", real_read)
        assert again != first and again.parent == first.parent, edited
        assert (again / prefix / f"{prefix}_casadi.py").read_text().startswith("# render")
    assert len(rendered) == 3
