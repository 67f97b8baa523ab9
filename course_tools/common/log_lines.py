"""Log lines that nothing of a student's can break: every record of the grader's process escapes
what is not printable in the values it shows.

A student chooses names (of files, folders, inbound entries) and text that end up in the
grader's log: a line break there forges a line ("every student graded 56/56"), an escape
sequence reaches the instructor's terminal (OSC 52 sets the clipboard). :func:`install` makes
every log record of the process escape the non-printable characters of its arguments (line
breaks included: an argument is one line) and those of its message other than line breaks and
tabs (a message the grader writes may span lines). ``nbgrader_config.py`` installs it in every
nbgrader command; :func:`shown` is the same escaping for a single value.
"""

from __future__ import annotations

import logging

_KEPT_IN_MESSAGES = "\n\t"


def shown(value: object, keep: str = "") -> str:
    """``value`` as a log line shows it: printable characters (and those of ``keep``) as they
    are, the others escaped (``\\x1b``, ``\\n``)."""
    text = value if isinstance(value, str) else str(value)
    return "".join(c if c.isprintable() or c in keep else repr(c)[1:-1] for c in text)


def _escaped(arg: object) -> object:
    """A record's argument, escaped unless it is a number (which %d and %f need)."""
    return arg if isinstance(arg, (int, float)) else shown(arg)


class EscapedRecord(logging.LogRecord):
    """A record whose arguments and message show no control character of their own."""

    def getMessage(self) -> str:
        if isinstance(self.args, tuple):
            self.args = tuple(_escaped(a) for a in self.args)
        elif isinstance(self.args, dict):
            self.args = {k: _escaped(v) for k, v in self.args.items()}
        return shown(super().getMessage(), keep=_KEPT_IN_MESSAGES)


def install() -> None:
    """Make every log record of this process an :class:`EscapedRecord` (once)."""
    if logging.getLogRecordFactory() is not EscapedRecord:
        logging.setLogRecordFactory(EscapedRecord)
