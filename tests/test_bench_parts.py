"""The benchmark driver that times the parts of the C hopf_point (derive/bench/hopf_point_parts.c,
``bench_codegen``'s breakdown for issue 12, goal 3) computes what it says it times: for every
shipped model it compiles under the strict flags with the model's generated C, its frequency
roots are those of the model's library, point for point and bit for bit, its zero-delay count
is the library's, and its floor (the generated bodies at the library's critical points) is
finite.  No timing is checked here (that is the benchmark's)."""

from __future__ import annotations

import ctypes
import math

import numpy as np
import pytest

from derive.models import load, shipped_models


@pytest.mark.parametrize("name", shipped_models())
def test_parts_driver_computes_what_it_times(name):
    from derive.backends import get_backend
    from derive.bench.bench_codegen import PARTS_CAPACITY, TAU_MAX, parts_driver, points

    desc = load(name)
    lib = get_backend("c", desc).lib
    accel = 0.1 if desc.default_values().get("A") is not None else 0.0
    rows = points(300, seed=7)
    arr, _ = lib.params_array(rows, accel)
    n = arr.shape[0]
    omega = np.zeros(n * PARTS_CAPACITY)
    count = np.full(n, -1, dtype=np.intc)
    driver = parts_driver(desc)
    ptr = ctypes.c_void_p
    p, w, k = (a.ctypes.data_as(ptr) for a in (arr, omega, count))

    driver.part_frequency_roots(p, n, w, PARTS_CAPACITY, k)
    nonzero = 0
    for i, row in enumerate(rows):
        st, roots = lib.frequency_roots(row, accel)
        assert st == 0, (name, i, st)
        assert count[i] == len(roots), (name, i)
        assert omega[i * PARTS_CAPACITY:i * PARTS_CAPACITY + count[i]].tolist() == roots
        nonzero += bool(roots)
    assert nonzero > n // 2, (name, nonzero)

    expected = sum(lib.unstable_roots_at_zero_delay(row, accel) for row in rows)
    assert driver.part_zero_delay(p, n) == float(expected)

    # the phases: every crossing frequency's from its branch-0 crossing, which the model's
    # crossings report at tau_0 = theta / omega; theta matches the root's delay equation
    sine, cosine = np.zeros(n * PARTS_CAPACITY), np.ones(n * PARTS_CAPACITY)
    missing = driver.part_phases(p, n, w, PARTS_CAPACITY, k, sine.ctypes.data_as(ptr),
                                 cosine.ctypes.data_as(ptr))
    assert missing == 0, (name, missing)
    for i, row in enumerate(rows[:40]):
        for j in range(count[i]):
            at = i * PARTS_CAPACITY + j
            theta = math.atan2(sine[at], cosine[at]) % (2 * math.pi)
            on_axis = lib.values("characteristic_on_axis", row, omega[at], theta / omega[at],
                                 A=accel)
            value, slope = complex(on_axis[0], on_axis[1]), complex(on_axis[2], on_axis[3])
            assert abs(value) <= 1e-9 * abs(slope) * omega[at], (name, i, j, on_axis)

    status, critical = lib.hopf_point_batch(rows, TAU_MAX, accel)
    assert (status == 0).sum() > n // 2
    status = np.ascontiguousarray(status, dtype=np.intc)
    critical = np.ascontiguousarray(critical)
    total = driver.part_floor(p, n, w, PARTS_CAPACITY, k, sine.ctypes.data_as(ptr),
                              cosine.ctypes.data_as(ptr), critical.ctypes.data_as(ptr),
                              status.ctypes.data_as(ptr))
    assert math.isfinite(total), (name, total)
