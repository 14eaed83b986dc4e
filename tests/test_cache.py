"""The on-disk expression cache gives back exactly the derived expressions."""

import sympy as sp

from derive import cache
from derive.expressions import quantities


def test_cache_round_trip(tmp_path, monkeypatch):
    monkeypatch.setenv("DERIVE_CACHE_DIR", str(tmp_path))
    monkeypatch.delenv("DERIVE_NO_CACHE", raising=False)
    cache.cached_quantities.cache_clear()
    first = cache.cached_quantities()  # computes and writes
    files = list(tmp_path.glob("quantities-*.json"))
    assert len(files) == 1
    cache.cached_quantities.cache_clear()
    loaded = cache.cached_quantities()  # reads
    fresh = quantities()
    assert set(loaded) == set(fresh) == set(first)
    for name, q in fresh.items():
        assert loaded[name].args == q.args
        assert sp.srepr(loaded[name].expr) == sp.srepr(q.expr), name
    cache.cached_quantities.cache_clear()


def test_corrupt_cache_is_ignored(tmp_path, monkeypatch):
    monkeypatch.setenv("DERIVE_CACHE_DIR", str(tmp_path))
    (tmp_path / f"quantities-{cache.source_key()}.json").write_text("{not json")
    cache.cached_quantities.cache_clear()
    assert "gamma" in cache.cached_quantities()
    cache.cached_quantities.cache_clear()
