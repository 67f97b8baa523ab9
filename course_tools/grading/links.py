"""Links that would run in a browser, in what a student wrote or displayed: found and removed.

nbconvert's ``SanitizeHTML`` cleans HTML, but a Markdown link's address is Markdown syntax
(``[x](javascript:...)``, ``[x][r]`` with ``[r]: javascript:...``, ``<javascript:...>``), which
nbconvert's Markdown renderer turns into a live ``<a href>`` on the feedback page and
formgrader's. And MathJax, which both pages load, makes a link of ``\\href{javascript:...}{x}``
in maths. This module finds such links and takes them out:

- :func:`safe_url`: ammonia's URL policy (the Rust sanitiser, through ``nh3``): an address is
  safe when it is relative or its scheme is one ammonia allows (``http``, ``https``,
  ``mailto`` ...; not ``javascript``, ``data``, ``vbscript``, ``file``), with notebooks'
  ``attachment:`` too; ammonia reads the scheme as a browser does (any case, leading spaces and
  control characters dropped, tabs and line breaks inside removed). The address is judged as
  written and with its HTML entities and %-escapes decoded, so that no decoding on the way to
  the browser can turn it into another scheme.
- :func:`unsafe_links`: what would be live in a Markdown text, seen by two parsers: markdown-it
  (CommonMark, the standard JupyterLab's renderer follows), whose link, image, autolink and
  reference-definition destinations are judged, and nbconvert's own renderer (mistune, which
  makes the feedback and formgrader's pages), whose HTML's link attributes are judged; and any
  ``\\href``, in the text, its decoded entities or the rendered page's text (MathJax reads the
  text a page shows, across tags).
- :func:`without_unsafe_links`: the text with each unsafe link replaced by its text (an image
  by its description, an autolink and a reference definition by nothing), or None when that
  leaves anything :func:`unsafe_links` finds (a link written across the lines of a quote, an
  ``\\href``): the caller then shows the text verbatim.
- :func:`without_autolinks`: the text for an HTML sanitiser, which would take ``<https://...>``
  for a tag.
"""

from __future__ import annotations

import functools
import html
import re
from dataclasses import dataclass
from html.parser import HTMLParser
from urllib.parse import unquote

import nh3
from markdown_it import MarkdownIt, rules_inline
from nbconvert.filters.markdown_mistune import IPythonRenderer, MarkdownWithMath

#: The schemes a link may have: ammonia's default list, and the notebook's attachments.
SAFE_SCHEMES = frozenset(nh3.ALLOWED_URL_SCHEMES) | {"attachment"}
#: The attributes whose value a browser follows or loads as an address.
URL_ATTRIBUTES = frozenset(
    {"href", "src", "xlink:href", "action", "formaction", "poster", "background", "data", "cite"}
)
#: MathJax's command that makes a link (its HTML extension; in every configuration of it).
HREF = "\\href"


def safe_url(url: str) -> bool:
    """Whether following or loading ``url`` runs nothing in a browser (see the module's
    docstring): ammonia keeps it as an ``<a href>`` as written and with its entities and
    %-escapes decoded."""
    decoded = html.unescape(url)
    return all(_ammonia_keeps(form) for form in {url, decoded, unquote(url), unquote(decoded)})


def _ammonia_keeps(url: str) -> bool:
    probe = f'<a href="{html.escape(url, quote=True)}">x</a>'
    kept = nh3.clean(
        probe, tags={"a"}, attributes={"a": {"href"}}, url_schemes=set(SAFE_SCHEMES), link_rel=None
    )
    return "href=" in kept


@dataclass(frozen=True)
class Link:
    """An unsafe link markdown-it found: its address, the source it was written as and what
    takes its place, or (a reference definition) the source lines ``lines`` that are removed."""

    url: str
    source: str = ""
    replacement: str = ""
    lines: tuple[int, int] | None = None


def unsafe_links(text: str) -> list[str]:
    """What in the Markdown ``text`` would be a live unsafe link or a MathJax ``\\href``, each
    as a short description; empty when nothing is."""
    try:
        found = [f"link to {link.url!r}" for link in _markdown_it_links(text)]
        rendered = _render(text)
    except Exception as error:  # a text the parsers choke on is shown verbatim, never trusted
        return [f"Markdown the parsers could not read ({type(error).__name__})"]
    found += [f"{name}={value!r}" for name, value in _html_urls(rendered) if not safe_url(value)]
    if has_href(text, rendered):
        found.append(HREF)
    return found


def without_unsafe_links(text: str) -> tuple[str, int] | None:
    """``text`` with its unsafe links replaced (see the module's docstring) and how many there
    were, or None when what is left would still hold anything :func:`unsafe_links` finds."""
    if has_href(text):
        return None
    try:
        links = _markdown_it_links(text)
    except Exception:
        return None
    if not links and not unsafe_links(text):
        return text, 0
    lines = re.split(r"(\r\n?|\n)", text)  # markdown-it's line breaks; odd items are breaks
    for link in links:
        if link.lines is not None:
            for line in range(*link.lines):
                lines[2 * line : 2 * line + 2] = [""] * len(lines[2 * line : 2 * line + 2])
    cleaned = "".join(lines)
    # Outer links first: a link's text may hold an unsafe image, replaced after it.
    for link in sorted(links, key=lambda link: -len(link.source)):
        if link.lines is None:
            cleaned = cleaned.replace(link.source, link.replacement)
    if unsafe_links(cleaned):  # a link written across the lines of a quote or a list item
        return None
    return cleaned, len(links)


def without_autolinks(text: str) -> str:
    """``text`` without its autolinks (``<https://...>``), for an HTML sanitiser, which would
    take them for tags."""
    env: dict = {}
    _commonmark().parse(text, env)
    for written in sorted(set(env.get("autolinks", [])), key=len, reverse=True):
        text = text.replace(written, "")
    return text


def has_href(text: str, rendered: str | None = None) -> bool:
    """Whether MathJax could find ``\\href`` in ``text`` (Markdown, or HTML when ``rendered`` is
    ``text`` itself): in it, in it with its entities decoded, or in the text the rendered page
    shows (which joins what tags split)."""
    views = [text, html.unescape(text)]
    if rendered is not None:
        views.append(_page_text(rendered))
    return any(HREF in view for view in views)


# -- markdown-it: the destinations, and where they are written -----------------------------------


def _markdown_it_links(text: str) -> list[Link]:
    """The unsafe links of ``text`` as CommonMark reads it: inline and reference links, images,
    autolinks, and the reference definitions themselves."""
    env: dict = {}
    _commonmark().parse(text, env)
    links = list(env.get("unsafe_links", []))
    definitions = list(env.get("references", {}).values()) + env.get("duplicate_refs", [])
    links += [
        Link(d["href"], lines=tuple(d["map"])) for d in definitions if not safe_url(d["href"])
    ]
    return links


@functools.cache
def _commonmark() -> MarkdownIt:
    """markdown-it for CommonMark with GitHub's tables and strikethrough, which takes every
    destination for a link (to be judged here) and records the unsafe ones."""
    md = MarkdownIt("commonmark").enable(["table", "strikethrough"])
    md.validateLink = lambda url: True
    for kind in ("link", "image", "autolink"):
        md.inline.ruler.at(kind, _recording(getattr(rules_inline, kind), kind))
    return md


def _recording(rule, kind: str):
    """markdown-it's inline rule ``rule``, which also notes each unsafe link it makes, with the
    source it spans and the text that replaces it, in ``env["unsafe_links"]``."""

    def rule_that_records(state, silent: bool) -> bool:
        start, count = state.pos, len(state.tokens)
        if kind == "link":
            label = (start + 1, state.md.helpers.parseLinkLabel(state, start, True))
        elif kind == "image":
            label = (start + 2, state.md.helpers.parseLinkLabel(state, start + 1, False))
        else:
            label = (start, start)  # an autolink leaves nothing
        state.pos = start
        if not rule(state, silent):
            return False
        if silent:
            return True
        # the first token the rule made (text pending before it comes first)
        made = next(t for t in state.tokens[count:] if t.type in ("link_open", "image"))
        url = made.attrGet("src" if kind == "image" else "href") or ""
        written = state.src[start : state.pos]
        if kind == "autolink":
            state.env.setdefault("autolinks", []).append(written)
        if not safe_url(str(url)):
            state.env.setdefault("unsafe_links", []).append(
                Link(str(url), written, state.src[label[0] : label[1]])
            )
        return True

    return rule_that_records


# -- nbconvert's renderer: the HTML the feedback and formgrader show ------------------------------


class _PlainImages(IPythonRenderer):
    """nbconvert's Markdown renderer, leaving an image's address as written (it would embed an
    attachment as a data: URL, or fail on a missing one)."""

    def image(self, text: str, url: str, title: str | None = None) -> str:
        return super(IPythonRenderer, self).image(text, url, title)  # mistune's own


@functools.cache
def _renderer() -> MarkdownWithMath:
    return MarkdownWithMath(renderer=_PlainImages(escape=False))


def _render(text: str) -> str:
    return _renderer().render(text)


class _Reader(HTMLParser):
    """The address attributes and the text of an HTML page."""

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.urls: list[tuple[str, str]] = []
        self.text: list[str] = []

    def handle_starttag(self, tag, attrs):
        self.urls += [(n, v or "") for n, v in attrs if n in URL_ATTRIBUTES]

    handle_startendtag = handle_starttag

    def handle_data(self, data):
        self.text.append(data)


def _read(page: str) -> _Reader:
    reader = _Reader()
    reader.feed(page)
    reader.close()
    return reader


def _html_urls(page: str) -> list[tuple[str, str]]:
    return _read(page).urls


def _page_text(page: str) -> str:
    return "".join(_read(page).text)
