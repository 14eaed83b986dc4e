"""The one Jinja environment of the project and the rendering function.

Templates are package data: ``derive/codegen/templates/<kind>/<NAME>.<ext>.jinja``; the
extension before ``.jinja`` picks the comment style of the "generated from ... -- do not
edit" banner that every generated file starts with (no dates, no tool versions, so
regeneration is byte-reproducible).
"""

from __future__ import annotations

import importlib.resources
from functools import cache
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    import jinja2

#: the templates (package data of derive.codegen)
TEMPLATE_DIR = Path(str(importlib.resources.files("derive.codegen") / "templates"))

_COMMENT = {".c": ("/* ", " */"), ".h": ("/* ", " */"), ".py": ("# ", "")}


@cache
def environment() -> jinja2.Environment:
    """StrictUndefined, trim_blocks, lstrip_blocks, keep_trailing_newline (see STYLE.md).
    Jinja2 is imported here, on the first render (finding a rendered model needs none)."""
    import jinja2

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
    return (f"{start}generated from derive/codegen/templates/{template} \N{EM DASH} do not "
            f"edit{end}")


def render(template: str, **context: object) -> str:
    """Render ``templates/<template>`` with plain data; ``banner`` is provided."""
    text = environment().get_template(template).render(banner=banner(template), **context)
    if not text.endswith("\n"):
        text += "\n"
    return text
