"""Text from the configuration or the results, escaped for the markup it is printed in.

The reports print text nobody reviewed as markup: the run's label, the assumptions and the
readings' reasons (config), the claims' evidence, the cells' reasons (results and config).  Such
text must read as text: no directive, role, hyperlink or substitution in reStructuredText
(``report/workflow.rst``), no Jinja tag (Snakemake renders that file as a Jinja template before
docutils sees it), no raw HTML, link or image in Markdown (``index.md``, ``readings.md``).

Every character that could start markup is backslash-escaped (both formats print an escaped
punctuation character as itself) and line breaks become spaces, so the text cannot begin a block
(a directive needs a line of its own).  In reStructuredText the Jinja delimiters ``{ } % #`` are
escaped one by one, so that no two of them are adjacent and no ``{{``, ``{%`` or ``{#`` is left
for Jinja; ``:`` is escaped so that ``javascript:...`` is not a standalone link.
"""

from __future__ import annotations

import re
from typing import Any

#: reStructuredText inline markup (``* ` _ | \``: emphasis, literals, roles, references and
#: substitutions; embedded URIs and citations need a backtick or ``_`` too), Jinja delimiters and
#: ``:`` of roles and URI schemes.  The first dot of ``..`` (comments, directives, targets) is escaped apart.
_RST_SPECIAL = re.compile(r"([\\*`_|{}%#:])")
_RST_DOTS = re.compile(r"\.(?=\.)")
#: Text shown as an inline literal as it is (``rst_literal``): names of cells, claims and files.
_RST_LITERAL_SAFE = re.compile(r"[A-Za-z0-9_.\-+/()=<>,' ]*")
#: Markdown (CommonMark, GitHub): emphasis, code, links and images (``[``: a ``(`` after plain text
#: is text), raw HTML and autolinks, tables, headings, strikethrough, entities; braces for
#: templating engines that read Markdown.
_MARKDOWN_SPECIAL = re.compile(r"([\\`*_\[\]<>|#~{}&])")


def one_line(value: Any) -> str:
    """``value`` as text on one line (line breaks and tabs become spaces)."""
    return re.sub(r"[\r\n\t\f\v\u2028\u2029\x85]+", " ", str(value))


def rst_text(value: Any) -> str:
    """``value`` as inline reStructuredText that renders as the text itself, also after Jinja."""
    return _RST_DOTS.sub(r"\\.", _RST_SPECIAL.sub(r"\\\1", one_line(value)))


def rst_literal(value: Any) -> str:
    """``value`` as an inline literal (````value````) when it is a plain name, else as :func:`rst_text`
    (a literal shows backslashes as they are, so it cannot escape a backtick or a Jinja tag)."""
    text = one_line(value)
    return f"``{text}``" if text and _RST_LITERAL_SAFE.fullmatch(text) and not text.startswith(" ") else rst_text(text)


def markdown_text(value: Any) -> str:
    """``value`` as inline Markdown that renders as the text itself (no HTML, link or emphasis)."""
    return _MARKDOWN_SPECIAL.sub(r"\\\1", one_line(value))
