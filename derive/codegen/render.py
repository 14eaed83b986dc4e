"""The one Jinja environment of the project and the rendering function.

Templates live in ``templates/<target>/<NAME>.<ext>.jinja``; the extension before ``.jinja``
picks the comment style of the "generated from ... -- do not edit" banner that every generated
file starts with (no dates, no tool versions, so regeneration is byte-reproducible).
"""

from __future__ import annotations

from functools import cache
from pathlib import Path

import jinja2

#: the repository's templates/ directory (next to the derive package)
TEMPLATE_DIR = Path(__file__).resolve().parents[2] / "templates"

_COMMENT = {".c": ("/* ", " */"), ".h": ("/* ", " */"), ".py": ("# ", "")}


@cache
def environment() -> jinja2.Environment:
    """StrictUndefined, trim_blocks, lstrip_blocks, keep_trailing_newline (see STYLE.md)."""
    return jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(TEMPLATE_DIR)),
        undefined=jinja2.StrictUndefined,
        trim_blocks=True,
        lstrip_blocks=True,
        keep_trailing_newline=True,
        autoescape=False,
        extensions=["jinja2.ext.do"],
    )


def banner(template: str) -> str:
    """First line of a generated file: where it comes from, in the file's comment syntax."""
    suffix = Path(template).with_suffix("").suffix
    start, end = _COMMENT[suffix]
    return f"{start}generated from templates/{template} \N{EM DASH} do not edit{end}"


def render(template: str, **context: object) -> str:
    """Render ``templates/<template>`` with plain data; ``banner`` is provided."""
    text = environment().get_template(template).render(banner=banner(template), **context)
    if not text.endswith("\n"):
        text += "\n"
    return text
