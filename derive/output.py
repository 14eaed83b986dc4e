"""Writing output files safely: the one place every command writes a file it was told to.

:func:`write_output` writes ``data`` (or what ``writer(path)`` produces) to what a path names:

* a regular file, or a path that does not exist yet: through a temporary file in the same
  folder, flushed, given the mode of the file it replaces (a new file: 0666 less the umask,
  as ``open`` would) and renamed over it, so the target is complete or untouched;
* a symbolic link: the same, at the file the link points to (the link stays a link);
* a device, FIFO or socket (``/dev/stdout``, a pipe): written through, never replaced.

Any failure (a read-only or full file system, a folder that does not exist, a directory in the
way) raises :class:`OutputError` with one line, and the temporary file is removed.
"""

from __future__ import annotations

import os
import stat
import tempfile
from collections.abc import Callable
from pathlib import Path


class OutputError(ValueError):
    """An output file that cannot be written (one line, for the command line)."""


def umask_mode() -> int:
    """0666 less the process's umask: the mode ``open`` gives a new file."""
    mask = os.umask(0o022)
    os.umask(mask)
    return 0o666 & ~mask


def _reason(exc: OSError) -> str:
    return exc.strerror or type(exc).__name__


def write_output(path: str | os.PathLike, data: bytes | str | None = None,
                 writer: Callable[[Path], None] | None = None) -> Path:
    """Write ``data`` (text is UTF-8 encoded) or let ``writer(tmp)`` write a file, to what
    ``path`` names (see the module docstring); return the path written to."""
    if (data is None) == (writer is None):
        raise TypeError("give exactly one of data and writer")
    if isinstance(data, str):
        data = data.encode("utf-8")
    given = Path(path)
    if str(path) == "":
        raise OutputError("output path is empty")
    target = Path(os.path.realpath(given))  # follows symbolic links, dangling ones too
    try:
        st = os.stat(target)
    except FileNotFoundError:
        st = None
    except OSError as exc:
        raise OutputError(f"cannot write {given}: {_reason(exc)}") from None
    if st is not None and stat.S_ISDIR(st.st_mode):
        raise OutputError(f"cannot write {given}: it is a directory")
    if st is not None and not stat.S_ISREG(st.st_mode):
        _write_through(given, target, data, writer)
        return target
    if not target.parent.is_dir():
        raise OutputError(f"output directory does not exist: {given.parent}")
    mode = stat.S_IMODE(st.st_mode) if st is not None else umask_mode()
    try:
        fd, name = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.",
                                    suffix=target.suffix or ".tmp")
    except OSError as exc:
        raise OutputError(f"cannot write {given}: {_reason(exc)}") from None
    tmp = Path(name)
    try:
        try:
            if data is not None:
                with os.fdopen(fd, "wb") as fh:
                    fh.write(data)
                    fh.flush()
                    os.fsync(fh.fileno())
            else:
                os.close(fd)
                writer(tmp)  # type: ignore[misc]
                with open(tmp, "rb+") as fh:
                    os.fsync(fh.fileno())
            os.chmod(tmp, mode)
            os.replace(tmp, target)
        except OSError as exc:
            raise OutputError(f"cannot write {given}: {_reason(exc)}") from None
    finally:
        tmp.unlink(missing_ok=True)
    return target


def _write_through(given: Path, target: Path, data: bytes | None,
                   writer: Callable[[Path], None] | None) -> None:
    """Write into a device, FIFO or socket as it is (opened without creating or replacing)."""
    if data is None:
        with tempfile.TemporaryDirectory() as tmp_dir:
            tmp = Path(tmp_dir) / f"output{target.suffix}"
            writer(tmp)  # type: ignore[misc]
            data = tmp.read_bytes()
    try:
        fd = os.open(target, os.O_WRONLY | getattr(os, "O_NOCTTY", 0))
    except OSError as exc:
        raise OutputError(f"cannot write {given}: {_reason(exc)}") from None
    try:
        with os.fdopen(fd, "wb", buffering=0) as fh:
            view = memoryview(data)
            while view:
                n = fh.write(view)
                if not n:
                    raise OSError(28, "No space left on device")
                view = view[n:]
    except OSError as exc:
        raise OutputError(f"cannot write {given}: {_reason(exc)}") from None
