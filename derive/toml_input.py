"""Reading the TOML files a user gives (model descriptions, parameter files), with limits.

Before parsing: at most :data:`MAX_BYTES` bytes are read (``/dev/zero`` or a huge file is
refused, not read to the end), the text must be UTF-8, tables and arrays may nest at most
:data:`MAX_DEPTH` deep and a dotted key may have at most :data:`MAX_KEY_PARTS` parts (Python's
TOML parser takes quadratic time in the parts of one key and recurses once per nesting level).
Every problem is a :class:`TomlInputError` with one line.
"""

from __future__ import annotations

import tomllib

#: the largest file read (the shipped descriptions are below 1 KiB)
MAX_BYTES = 16 * 1024
#: the deepest nesting of tables and arrays (a model description needs 2)
MAX_DEPTH = 8
#: the most parts of one dotted key (a.b.c has 3)
MAX_KEY_PARTS = 16



class TomlInputError(ValueError):
    """A TOML input that is refused (one line, for the command line)."""


def read_limited(path: str, what: str) -> bytes:
    """At most MAX_BYTES bytes of a file (``what`` names it in the messages)."""
    if str(path) == "":
        raise TomlInputError(f"{what}: the path is empty")
    try:
        with open(path, "rb") as fh:
            data = fh.read(MAX_BYTES + 1)
    except FileNotFoundError:
        raise TomlInputError(f"{what} not found: {path}") from None
    except IsADirectoryError:
        raise TomlInputError(f"{what} {path} is a directory") from None
    except OSError as exc:
        raise TomlInputError(f"cannot read {what} {path}: {exc.strerror}") from None
    if len(data) > MAX_BYTES:
        raise TomlInputError(f"{what} {path} is larger than {MAX_BYTES} bytes")
    return data


def nesting_depth(text: str) -> int:
    """The deepest nesting of [ and { outside strings and comments (a cheap scan; the parser
    checks the syntax)."""
    depth = deepest = 0
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if c == "#":
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif text.startswith('"""', i) or text.startswith("'''", i):
            j = text.find(text[i:i + 3], i + 3)
            i = n if j < 0 else j + 2
        elif c == '"':
            i += 1
            while i < n and text[i] not in '"\n':
                i += 2 if text[i] == "\\" else 1
        elif c == "'":
            j = text.find("'", i + 1)
            i = n if j < 0 else j
        elif c in "[{":
            depth += 1
            deepest = max(deepest, depth)
        elif c in "]}":
            depth = max(0, depth - 1)
        i += 1
    return deepest


def longest_key(text: str) -> int:
    """The most parts of a key (before = on a line, or in a [table] header), counted by its
    dots (a cheap scan: a quoted dot counts too)."""
    most = 0
    for line in text.splitlines():
        line = line.lstrip()
        if line.startswith("["):
            key = line.split("]", 1)[0]
        elif "=" in line:
            key = line.split("=", 1)[0]
        else:
            continue
        most = max(most, key.count(".") + 1)
    return most


def parse_limited(data: bytes, what: str) -> dict:
    """The TOML document of ``data`` within the limits of this module."""
    if len(data) > MAX_BYTES:
        raise TomlInputError(f"{what} is larger than {MAX_BYTES} bytes")
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        raise TomlInputError(f"{what} is not UTF-8 text") from None
    if nesting_depth(text) > MAX_DEPTH:
        raise TomlInputError(f"{what}: tables or arrays nested deeper than {MAX_DEPTH}")
    if longest_key(text) > MAX_KEY_PARTS:
        raise TomlInputError(f"{what}: a dotted key of more than {MAX_KEY_PARTS} parts")
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise TomlInputError(f"malformed TOML in {what}: {exc}") from None
    except RecursionError:
        raise TomlInputError(f"{what}: nested too deeply") from None
