"""Benchmarks (``make bench``) and the tooling they share."""

from __future__ import annotations

import resource


def children_cpu() -> float:
    """CPU seconds (user + system) of the finished child processes of this process: the
    difference around a subprocess is what it (and its own children) used."""
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime
