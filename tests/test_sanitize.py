"""No active content from a student reaches the instructor's or a student's browser: the
autograded notebook (what formgrader shows and the feedback is made of) holds the student's
outputs and editable text only as nbconvert's sanitizer leaves them. Checked on the page
nbconvert renders, with an HTML parser: no script of the student's, no event handler, no
``javascript:`` link."""

from __future__ import annotations

from html.parser import HTMLParser

import nbformat
import pytest
from nbconvert import HTMLExporter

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


class ActiveContent(HTMLParser):
    """Collects what would run: script bodies, event handlers and javascript: URLs that carry
    a payload's marker."""

    def __init__(self):
        super().__init__()
        self.found: list[str] = []
        self._in_script = False

    def handle_starttag(self, tag, attrs):
        self._in_script = tag == "script"
        for name, value in attrs:
            value = value or ""
            if "pwned" in value and (name.startswith("on") or "javascript:" in value.lower()):
                self.found.append(f"<{tag} {name}={value!r}>")

    def handle_endtag(self, tag):
        self._in_script = False

    def handle_data(self, data):
        if self._in_script and "pwned" in data:
            self.found.append(f"<script>{data.strip()[:60]}")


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


def active_content(nb) -> list[str]:
    body, _ = HTMLExporter(template_name="lab").from_notebook_node(nb)
    parser = ActiveContent()
    parser.feed(body)
    return parser.found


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
