"""What of a page would be active in a browser, read with an HTML parser: the tests' check
that a page shows a student's content inert (tests/test_sanitize.py and the end-to-end tests).

Found: a script body, an event handler, or a link address (any attribute) whose scheme, read as
a browser reads it, is ``javascript:``, ``data:`` or ``vbscript:``, each only when it carries a
payload's marker (``pwned``), so that the page's own scripts and inline figures do not count;
and MathJax's ``\\href`` anywhere in the text MathJax typesets (outside code, across tags).
"""

from __future__ import annotations

import re
from html.parser import HTMLParser

import nbformat
from nbconvert import HTMLExporter

UNSAFE_SCHEMES = ("javascript", "data", "vbscript")
#: Elements whose text MathJax does not typeset (its skipTags), and scripts and styles.
VERBATIM = {"pre", "code", "script", "style", "textarea"}
VOID = {"area", "base", "br", "col", "embed", "hr", "img", "input", "link", "meta", "source", "wbr"}


def browser_scheme(url: str) -> str | None:
    """The scheme a browser reads in ``url`` (WHATWG URL: leading and trailing C0 controls and
    spaces dropped, tabs and line breaks removed, any case), or None for a relative URL."""
    url = re.sub(r"[\t\n\r]", "", url.strip("".join(map(chr, range(33)))))
    match = re.match(r"([a-zA-Z][a-zA-Z0-9+.-]*):", url)
    return match.group(1).lower() if match else None


class ActiveContent(HTMLParser):
    """Collects what would run: script bodies, event handlers, links with an unsafe scheme that
    carry a payload's marker, and MathJax's ``\\href`` in typeset text."""

    def __init__(self):
        super().__init__()
        self.found: list[str] = []
        self.typeset: list[str] = []  # the text MathJax reads
        self._open: list[str] = []

    def handle_starttag(self, tag, attrs):
        if tag not in VOID:
            self._open.append(tag)
        for name, value in attrs:
            value = value or ""
            if "pwned" in value and (
                name.startswith("on") or browser_scheme(value) in UNSAFE_SCHEMES
            ):
                self.found.append(f"<{tag} {name}={value!r}>")

    def handle_startendtag(self, tag, attrs):
        self.handle_starttag(tag, attrs)
        if tag not in VOID:
            self.handle_endtag(tag)

    def handle_endtag(self, tag):
        if tag in self._open:
            del self._open[len(self._open) - 1 - self._open[::-1].index(tag) :]

    def handle_data(self, data):
        if self._open[-1:] == ["script"] and "pwned" in data:
            self.found.append(f"<script>{data.strip()[:60]}")
        if not VERBATIM & set(self._open):
            self.typeset.append(data)

    def close(self):
        super().close()
        text = "".join(self.typeset)  # MathJax reads maths across the tags inside it
        for match in re.finditer(r"\\href", text):
            self.found.append(f"typeset {text[match.start() : match.start() + 60]!r}")


def page_findings(page: str) -> list[str]:
    """What would be active in the HTML ``page``."""
    parser = ActiveContent()
    parser.feed(page)
    parser.close()
    return parser.found


def active_content(nb: nbformat.NotebookNode, template: str = "lab") -> list[str]:
    """What would be active in the page nbconvert renders of ``nb``."""
    body, _ = HTMLExporter(template_name=template).from_notebook_node(nb)
    return page_findings(body)
