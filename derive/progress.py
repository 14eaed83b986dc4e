"""Progress bars (rich) for sweeps, charts and figures: shown only on a terminal, never under
--json or when stderr is piped."""

from __future__ import annotations

import sys
from collections.abc import Iterable, Iterator
from contextlib import contextmanager
from typing import TypeVar

T = TypeVar("T")


def enabled(quiet: bool = False) -> bool:
    return not quiet and sys.stderr.isatty()


@contextmanager
def status(text: str, quiet: bool = False) -> Iterator[None]:
    if not enabled(quiet):
        yield
        return
    from rich.console import Console

    with Console(stderr=True).status(text):
        yield


def track(items: Iterable[T], description: str, total: int | None = None,
          quiet: bool = False) -> Iterator[T]:
    if not enabled(quiet):
        yield from items
        return
    from rich.console import Console
    from rich.progress import track as rich_track

    yield from rich_track(items, description=description, total=total,
                          console=Console(stderr=True), transient=True)
