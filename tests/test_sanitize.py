"""No active content from a student reaches the instructor's or a student's browser: the
autograded notebook (what formgrader shows and the feedback is made of) holds the student's
outputs and editable text only as nbconvert's sanitizer leaves them, without the unsafe links
of its Markdown and maths. Checked on the page nbconvert renders, with an HTML parser: no
script of the student's, no event handler, no link whose scheme, read as a browser reads it,
is ``javascript:``, ``data:`` or ``vbscript:``, and no MathJax ``\\href`` outside code."""

from __future__ import annotations

import re

import nbformat
import pytest
from active_content import active_content

from course_tools.grading import links
from course_tools.grading.autograde import SanitizeStudentContent

PAYLOADS = {
    "text/html": [
        "<script>alert('pwned-1')</script>",
        "<img src=x onerror=\"alert('pwned-2')\">",
        "<a href=\"javascript:alert('pwned-3')\">click</a>",
        "<svg><script>alert('pwned-4')</script></svg>",
        "<div onmouseover=\"alert('pwned-5')\">hover</div>",
        "<iframe src=\"javascript:alert('pwned-6')\"></iframe>",
    ],
    "application/javascript": ["alert('pwned-7')"],
    "image/svg+xml": ["<svg xmlns='http://www.w3.org/2000/svg' onload=\"alert('pwned-8')\"/>"],
}
MARKDOWN = "My answer <script>alert('pwned-9')</script> and <img src=x onerror=alert('pwned-10')>"


def hostile_notebook() -> nbformat.NotebookNode:
    cells = [nbformat.v4.new_markdown_cell(MARKDOWN)]
    for mime, payloads in PAYLOADS.items():
        for payload in payloads:
            cell = nbformat.v4.new_code_cell("display(...)")
            cell.outputs = [nbformat.v4.new_output("display_data", data={mime: payload})]
            cells.append(cell)
    locked = nbformat.v4.new_markdown_cell("The course's own text: $a < b$ and `x<y`.")
    locked.metadata["nbgrader"] = {"locked": True, "grade": False, "solution": False}
    cells.append(locked)
    return nbformat.v4.new_notebook(cells=cells)


def test_the_check_finds_the_payloads_of_an_unsanitised_notebook():
    found = active_content(hostile_notebook())
    assert len(found) >= 8, found


# A JavaScript-only output has no data left once sanitised: nbconvert says it cannot show it.
@pytest.mark.filterwarnings("ignore:Your element with mimetype:UserWarning")
def test_no_payload_survives_the_sanitiser():
    nb, _ = SanitizeStudentContent()(hostile_notebook(), {})  # as nbgrader calls it
    assert active_content(nb) == []
    assert "as text" in nb.cells[0].source and "pwned-9" in nb.cells[0].source
    assert nb.cells[-1].source == "The course's own text: $a < b$ and `x<y`."


@pytest.mark.parametrize(
    "text",
    ["My answer: singular at the poles, θ = 0 or π.", "**bold**, *it*, <b>b</b> & a > b"],
)
def test_a_student_cell_without_active_html_is_left_alone(text):
    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_markdown_cell(text)])
    nb, _ = SanitizeStudentContent()(nb, {})
    assert nb.cells[0].source == text


# -- links: Markdown's own syntax, maths, and the schemes as browsers read them ------------------

# A student's Markdown whose links would run when clicked: each is taken out of the cell (its
# text stays), so that the payload's marker is nowhere in it.
REMOVED_LINKS = {
    "inline": "[click](javascript:alert('pwned-20'))",
    "inline, any case": "[click](JaVaScRiPt:alert('pwned-21'))",
    "inline, leading spaces": "[click](   javascript:alert('pwned-22'))",
    "inline, in angle brackets": "[click](<javascript:alert('pwned-23')>)",
    "inline, entities in the scheme": "[click](&#106;ava&#x73;cript:alert('pwned-24'))",
    "inline, a tab entity in the scheme": "[click](java&#x09;script:alert('pwned-25'))",
    "inline, a named entity for the colon": "[click](javascript&colon;alert('pwned-26'))",
    "inline, with a title": "[click](javascript:alert('pwned-27') \"title\")",
    "reference": "[click][r]\n\n[r]: javascript:alert('pwned-28')",
    "shortcut reference": "[click]\n\n[click]: javascript:alert('pwned-29')",
    "reference in a quote": "> [click][r]\n>\n> [r]: <javascript:alert('pwned-30')>",
    "autolink": "<javascript:alert('pwned-31')>",
    "image": "![click](javascript:alert('pwned-32'))",
    "image inside a link": "[![click](javascript:alert('pwned-33'))](https://example.org)",
    "data: URL": "[click](data:text/html,%3Cscript%3Ealert('pwned-34')%3C/script%3E)",
    "vbscript: URL": "[click](vbscript:msgbox('pwned-35'))",
    "in a list and a table": "- [click](javascript:alert('pwned-36'))\n\n| a |\n|---|\n"
    "| [click](javascript:alert('pwned-36')) |",
}
# ... and Markdown shown as text (verbatim, in a fenced block: neither a link nor maths).
SHOWN_AS_TEXT = {
    "raw HTML link": "<a href=\"javascript:alert('pwned-40')\">click</a>",
    "raw HTML link, a tab entity": "<a href=\"java&#x09;script:alert('pwned-41')\">x</a>",
    "raw HTML image": "<img src=\"javascript:alert('pwned-42')\">",
    "SVG link": "<svg><a xlink:href=\"javascript:alert('pwned-43')\"><text>x</text></a></svg>",
    "href in inline maths": "$\\href{javascript:alert('pwned-44')}{click}$",
    "href in display maths": "$$\\href{javascript:alert('pwned-45')}{click}$$",
    "href written with entities": "&#36;&#92;href{javascript:alert('pwned-46')}{click}&#36;",
    "href split by a tag": "&#36;\\hr<b></b>ef{javascript:alert('pwned-47')}{click}&#36;",
    "href to a safe address": "$\\href{https://example.org}{click}$",
    "link written across the lines of a quote": "> [cl\n> ick](javascript:alert('pwned-48'))",
}
# Honest Markdown, left exactly as it is.
HONEST = {
    "links": "[the book](https://example.org/book), [mail](mailto:a@example.org), "
    "[notes](../notes/chapter3.html), [below](#section-2), <https://example.org>",
    "reference": "[the book][book]\n\n[book]: https://example.org/book 'Modern Robotics'",
    "images": "![a figure](attachment:figure.png) and ![a plot](figures/plot.png)",
    "maths": "$R = e^{[\\hat\\omega]\\theta}$ and $$\\int_0^1 x\\,dx = \\tfrac{1}{2}$$",
    "code": "`javascript:alert(1)` is an address, `[x](javascript:y)` a link, in code",
}
PNG = (  # one pixel
    "iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR4nGNgYGD4DwABBAEAwS2OUAAAAABJRU5ErkJggg=="
)


def markdown_cell(text: str) -> nbformat.NotebookNode:
    cell = nbformat.v4.new_markdown_cell(text)
    if "attachment:" in text:
        cell.attachments = {"figure.png": {"image/png": PNG}}
    return cell


def sanitised(cell) -> nbformat.NotebookNode:
    nb, _ = SanitizeStudentContent()(nbformat.v4.new_notebook(cells=[cell]), {})
    return nb


@pytest.mark.parametrize("text", REMOVED_LINKS.values(), ids=REMOVED_LINKS)
def test_an_unsafe_link_of_the_students_markdown_is_removed(text):
    nb = sanitised(markdown_cell(text))
    source = nb.cells[0].source
    assert "pwned" not in source and "removed" in source, source  # and a note says so
    assert "click" in source or "[click" not in text  # a link's text stays
    assert active_content(nb) == []


def test_the_check_finds_the_live_links_of_unsanitised_markdown():
    live = {k: v for k, v in REMOVED_LINKS.items() if "tab entity" not in k}  # %09: relative
    nb = nbformat.v4.new_notebook(cells=[markdown_cell(text) for text in live.values()])
    found = " ".join(active_content(nb))
    assert all(re.search(rf"pwned-{m}\b", found) for t in live.values() for m in marks(t)), found


def marks(text: str) -> list[str]:
    return re.findall(r"pwned-(\d+)", text)


@pytest.mark.parametrize("text", SHOWN_AS_TEXT.values(), ids=SHOWN_AS_TEXT)
def test_a_cell_with_a_link_that_cannot_be_removed_alone_is_shown_as_text(text):
    nb = sanitised(markdown_cell(text))
    source = nb.cells[0].source
    assert "as text" in source and text in source, source
    assert active_content(nb) == []


def test_the_check_finds_the_typeset_href_of_unsanitised_markdown():
    texts = [v for k, v in SHOWN_AS_TEXT.items() if "href" in k]
    nb = nbformat.v4.new_notebook(cells=[markdown_cell(text) for text in texts])
    assert len([f for f in active_content(nb) if f.startswith("typeset")]) == len(texts)


@pytest.mark.parametrize("text", HONEST.values(), ids=HONEST)
def test_honest_links_images_and_maths_are_left_alone(text):
    assert sanitised(markdown_cell(text)).cells[0].source == text


def output_cell(mime: str, text: str) -> nbformat.NotebookNode:
    cell = nbformat.v4.new_code_cell("display(...)")
    plain = "<IPython.core.display.Object object>"
    cell.outputs = [nbformat.v4.new_output("display_data", data={mime: text, "text/plain": plain})]
    return cell


# What a student's code displays: unsafe links removed, or the output shown as plain text.
HOSTILE_OUTPUTS = {
    "Markdown links": (
        "text/markdown",
        "[click](javascript:alert('pwned-50')) and <javascript:alert('pwned-51')>",
    ),
    "Markdown reference": ("text/markdown", "[click][r]\n\n[r]: JAVASCRIPT:alert('pwned-52')"),
    "Markdown href": ("text/markdown", "$\\href{javascript:alert('pwned-53')}{click}$"),
    "HTML link": ("text/html", "<a href=\"JaVa&#x09;ScRiPt:alert('pwned-54')\">click</a>"),
    "HTML href": ("text/html", "<p>$\\href{javascript:alert('pwned-55')}{click}$</p>"),
    "HTML href with entities": (
        "text/html",
        "<p>&#36;&#92;href{javascript:alert('pwned-56')}{click}&#36;</p>",
    ),
    "LaTeX href": ("text/latex", "$\\href{javascript:alert('pwned-57')}{click}$"),
    "SVG link": (
        "image/svg+xml",
        "<svg xmlns='http://www.w3.org/2000/svg' xmlns:xlink='http://www.w3.org/1999/xlink'>"
        "<a xlink:href=\"javascript:alert('pwned-58')\"><text y='10'>click</text></a></svg>",
    ),
}


@pytest.mark.parametrize(("mime", "text"), HOSTILE_OUTPUTS.values(), ids=HOSTILE_OUTPUTS)
def test_no_unsafe_link_of_an_output_survives(mime, text):
    nb = sanitised(output_cell(mime, text))
    assert active_content(nb) == []
    data = nb.cells[0].outputs[0].data
    shown = data.get(mime, "")
    assert not re.search(r"href=\S*pwned|\]\(\S*pwned|<javascript", shown), data


def test_the_check_finds_the_unsafe_links_of_unsanitised_outputs():
    # nbconvert shows an SVG output as an <img> of a data: URL, where links never run.
    live = [(m, t) for m, t in HOSTILE_OUTPUTS.values() if m != "image/svg+xml"]
    nb = nbformat.v4.new_notebook(cells=[output_cell(m, t) for m, t in live])
    found = " ".join(active_content(nb))
    assert all(f"pwned-{m}" in found for _, t in live for m in marks(t)), found


@pytest.mark.parametrize(
    ("mime", "text"),
    [
        ("text/markdown", "See [the book](https://example.org/book) and $a^2$."),
        ("text/html", '<a href="https://example.org/book">the book</a> $a^2$'),
        ("text/latex", "$R = e^{[\\hat\\omega]\\theta}$"),
    ],
)
def test_an_honest_output_is_left_alone(mime, text):
    assert sanitised(output_cell(mime, text)).cells[0].outputs[0].data[mime] == text


@pytest.mark.parametrize(
    ("url", "safe"),
    [
        ("javascript:alert(1)", False),
        ("JaVaScRiPt:alert(1)", False),
        ("  javascript:alert(1)", False),
        ("\x01javascript:alert(1)", False),
        ("java\tscript:alert(1)", False),
        ("java\nscript:alert(1)", False),
        ("java%09script:alert(1)", False),  # relative to a browser, but not once decoded
        ("&#106;avascript:alert(1)", False),
        ("javascript&colon;alert(1)", False),
        ("data:text/html,<script>alert(1)</script>", False),
        ("vbscript:msgbox(1)", False),
        ("file:///etc/passwd", False),
        ("https://example.org/a?b=c#d", True),
        ("mailto:a@example.org", True),
        ("attachment:figure.png", True),
        ("../notes/chapter3.html", True),
        ("#section-2", True),
        ("", True),
    ],
)
def test_safe_url_reads_the_scheme_as_a_browser_does(url, safe):
    assert links.safe_url(url) is safe
