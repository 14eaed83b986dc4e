"""Spectral roots for a described model (:mod:`derive.description`), retarded case.

The characteristic function of a description, D(lambda) = lambda^2 - (a + b) +
sum_n (p_n + d_n lambda) e^{-n lambda tau} (:func:`derive.generalised.characteristic_function`,
checked there against the full model's linearisation), is det(lambda I - A_0 -
sum_n A_n e^{-n lambda tau}) of the first-order system y = (phi, phi') with
A_0 = [[0, 1], [a + b, 0]] and A_n = [[0, 0], [-p_n, -d_n]].  Its rightmost roots come from the
Chebyshev collocation of the infinitesimal generator on [-N tau, 0] (N the largest delay
multiple), polished by Newton on D.  Neutral descriptions (acceleration feedback) are refused:
this discretisation is for retarded equations.
"""

from __future__ import annotations

import numpy as np

from derive.description import DescriptionError, ModelDescription
from derive.model_analysis import _ev
from derive.numeric.linear import _barycentric_row, _cheb
from derive.parameters import PhysicalParameters


def delay_matrices(desc: ModelDescription, params: PhysicalParameters,
                   ) -> tuple[np.ndarray, dict[int, np.ndarray]]:
    """A_0 and {n: A_n} of the first-order form of the description's linearisation."""
    if desc.neutral:
        raise DescriptionError(f"model {desc.name}: the spectral method here is for retarded "
                               "equations; acceleration feedback makes it neutral")
    ab = float(_ev(desc, "a", params, 0.0) + _ev(desc, "b", params, 0.0))
    fr = float(_ev(desc, "F_r", params, 0.0))
    a0 = np.array([[0.0, 1.0], [ab, 0.0]])
    mats: dict[int, np.ndarray] = {}
    for ch in desc.channels:
        m = mats.setdefault(ch.delay, np.zeros((2, 2)))
        if ch.signal == "position":
            m[1, 0] -= params.P
        elif ch.signal == "foot":
            m[1, 0] -= fr
        elif ch.signal == "velocity":
            m[1, 1] -= params.D
    return a0, mats


def generator_matrix(desc: ModelDescription, params: PhysicalParameters, tau: float,
                     nodes: int = 40) -> np.ndarray:
    """Spectral discretisation of the infinitesimal generator on [-N tau, 0]."""
    a0, mats = delay_matrices(desc, params)
    big_n = desc.max_delay
    x, d = _cheb(nodes)
    m = np.kron(d * (2.0 / (big_n * tau)), np.eye(2))
    row0 = np.zeros((2, 2 * (nodes + 1)))
    row0[:, 0:2] += a0
    for n, an in mats.items():
        ell = _barycentric_row(x, 1.0 - 2.0 * n / big_n)  # theta = -n tau
        row0 += np.kron(ell[None, :], an)
    m[0:2, :] = row0
    return m


def _polish(desc: ModelDescription, params: PhysicalParameters, tau: float,
            lam: complex) -> complex:
    for _ in range(30):
        f = complex(_ev(desc, "characteristic", params, 0.0, lam, tau))
        h = 1e-7 * (1.0 + abs(lam))
        df = (complex(_ev(desc, "characteristic", params, 0.0, lam + h, tau)) - f) / h
        if df == 0:
            break
        step = f / df
        lam -= step
        if abs(step) <= 1e-14 * (1.0 + abs(lam)):
            break
    return lam


def rightmost_roots(desc: ModelDescription, params: PhysicalParameters, tau: float,
                    count: int = 8, nodes: int = 40) -> np.ndarray:
    """The ``count`` rightmost characteristic roots at delay tau (spectral + Newton)."""
    if not (np.isfinite(tau) and tau > 0):
        raise ValueError(f"tau must be a finite number > 0, got {tau}")
    eig = np.linalg.eigvals(generator_matrix(desc, params, tau, nodes))
    eig = eig[np.argsort(-eig.real)][: 2 * count + 2]
    roots: list[complex] = []
    for lam0 in eig:
        lam = _polish(desc, params, tau, complex(lam0))
        if abs(lam - lam0) > 0.1 * (1.0 + abs(lam0)):
            lam = complex(lam0)
        if all(abs(lam - r) > 1e-8 * (1.0 + abs(lam)) for r in roots):
            roots.append(lam)
    return np.array(sorted(roots, key=lambda z: (-z.real, -z.imag))[:count])


def unstable_root_count(desc: ModelDescription, params: PhysicalParameters, tau: float) -> int:
    return int(np.count_nonzero(rightmost_roots(desc, params, tau).real > 0))
