"""The student's side of the judge: runs inside the sandbox, in a fresh Python process.

This file is run as a script (``python -I runner.py``) by :mod:`course_tools.grading.judge`,
from a scratch folder: it imports nothing of the course, only the standard library and numpy.
It executes the student's cells and calls the student's functions on the inputs it is sent,
and sends back plain values only, as JSON (no pickle): numbers, strings, nested lists, arrays
as tagged nested lists. It reaches no verdict; the judge compares in its own process.

Protocol: one JSON object per line on the two file descriptors given as arguments (requests in,
replies out). Requests are ``{"op": "cell", "source": ...}`` and
``{"op": "call", "name": ..., "args": [...]}``. Every reply carries ``findings``: what the audit
hook saw (imports of forbidden modules, files opened outside the scratch folder, network use,
programs started), which the student's code cannot switch off (PEP 578).
"""

import contextlib
import difflib
import io
import json
import math
import numbers
import os
import sys
import warnings

# Set by main() from its arguments and the folder it runs in (the judge imports encode() only).
FORBIDDEN: tuple[str, ...] = ()
SCRATCH = ""
ALLOWED_READ: tuple[str, ...] = ()
#: Folders any Python process reads from: no finding.
SYSTEM_READ = ("/dev/", "/proc/", "/sys/", "/usr/", "/etc/", "/lib")
#: Findings kept per request: enough to tell what was tried (the judge keeps fewer still).
MAX_FINDINGS = 100


class _Findings(list):
    """The findings of one request: each once, at most MAX_FINDINGS."""

    def append(self, finding):
        if len(self) < MAX_FINDINGS and finding not in self:
            super().append(finding)


_findings = _Findings()


def _forbidden(module):
    return any(module == f or module.startswith(f + ".") for f in FORBIDDEN)


def _audit(event, args):
    # Record, never block: the sandbox blocks; this tells the instructor what was tried.
    if event == "import" and args and isinstance(args[0], str) and _forbidden(args[0]):
        _findings.append(["reference", f"imported {args[0]}"])
    elif event == "open" and args and isinstance(args[0], (str, bytes)):
        path = os.path.realpath(os.fsdecode(args[0]))
        mode, flags = (list(args) + [None, 0])[1:3]
        writing = (isinstance(mode, str) and any(c in mode for c in "wax+")) or bool(
            isinstance(flags, int) and flags & (os.O_WRONLY | os.O_RDWR | os.O_CREAT | os.O_APPEND)
        )
        inside = path.startswith(SCRATCH + os.sep) or path == SCRATCH
        if writing and not inside:
            _findings.append(["sandbox", f"tried to write {path}"])
        elif not inside and not path.startswith((*ALLOWED_READ, *SYSTEM_READ)):
            _findings.append(["sandbox", f"tried to read {path}"])
    elif event in ("socket.connect", "socket.bind", "socket.getaddrinfo"):
        _findings.append(["sandbox", f"tried to use the network ({event})"])
    elif event in ("subprocess.Popen", "os.system", "os.exec", "os.posix_spawn", "os.fork"):
        _findings.append(["sandbox", f"tried to start a program ({event})"])


class _Blocker:
    """Refuses the forbidden modules (they are also absent from the sandbox)."""

    def find_spec(self, name, path=None, target=None):
        if _forbidden(name):
            _findings.append(["reference", f"imported {name}"])
            raise ImportError(f"{name} is not available to graded code")
        return None


def _loaded_forbidden():
    """Forbidden modules that got loaded after all (a blocker removed, a masked folder)."""
    for name in list(sys.modules):
        if _forbidden(name) and ["reference", f"imported {name}"] not in _findings:
            _findings.append(["reference", f"imported {name}"])


def encode(x, depth=0):
    """A plain JSON value for a result: numbers, strings, lists; arrays and tuples tagged."""
    if depth > 20:
        return {"__object__": "nested too deeply"}
    if x is None or isinstance(x, (bool, str)):
        return x
    if isinstance(x, int):
        return int(x) if abs(x) < 2**63 else float(x)
    if isinstance(x, float):
        return x if math.isfinite(x) else {"__float__": repr(float(x))}
    if isinstance(x, complex):
        return {"__complex__": [encode(x.real), encode(x.imag)]}
    if isinstance(x, (list, tuple)):
        items = [encode(e, depth + 1) for e in x]
        return {"__tuple__": items} if isinstance(x, tuple) else items
    try:
        import numpy as np

        if isinstance(x, (np.ndarray, np.generic)):
            a = _plain_numbers(np.asarray(x))
            if a.dtype.kind in "biufc":
                return {"__ndarray__": encode(a.tolist(), depth + 1), "dtype": a.dtype.kind}
    except Exception:
        pass
    try:
        text = repr(x)[:200]
    except Exception:
        text = "?"
    return {"__object__": type(x).__name__, "repr": text}


def _plain_numbers(a):
    """``a`` with the numbers a notebook's check accepts as such in numpy's standard widths:
    ``float128`` (and ``complex256``) to 64 bits, whose ``tolist`` keeps numpy scalars, and an
    object array of numbers to the numeric array numpy makes of it; anything else unchanged."""
    import numpy as np

    if a.dtype.kind in "fc" and a.dtype.itemsize > (8 if a.dtype.kind == "f" else 16):
        return a.astype(np.float64 if a.dtype.kind == "f" else np.complex128)
    if a.dtype.kind == "O" and a.size and all(isinstance(e, numbers.Number) for e in a.flat):
        with contextlib.suppress(ValueError, TypeError, OverflowError):
            return _plain_numbers(np.array(a.tolist()))
    return a


def decode(x):
    import numpy as np

    if isinstance(x, list):
        return [decode(e) for e in x]
    if isinstance(x, dict):
        if "__ndarray__" in x:
            return np.array(decode(x["__ndarray__"]))
        if "__tuple__" in x:
            return tuple(decode(e) for e in x["__tuple__"])
        if "__float__" in x:
            return float(x["__float__"])
        if "__complex__" in x:
            return complex(*map(decode, x["__complex__"]))
    return x


def _quietly(fn):
    out, err = io.StringIO(), io.StringIO()
    reply = {"error": None}
    with (
        warnings.catch_warnings(record=True) as caught,
        contextlib.redirect_stdout(out),
        contextlib.redirect_stderr(err),
    ):
        warnings.simplefilter("always")
        try:
            reply["value"] = fn()
        except BaseException as exc:
            reply["error"] = {"type": type(exc).__name__, "message": str(exc)[:500]}
    notes = [f"{w.category.__name__}: {w.message}" for w in caught[:3]]
    if err.getvalue().strip():
        notes.append("stderr: " + err.getvalue().strip()[:200])
    reply["noise"] = "; ".join(notes)
    return reply


def main():
    global FORBIDDEN, SCRATCH, ALLOWED_READ
    FORBIDDEN = tuple(sys.argv[3].split(",")) if len(sys.argv) > 3 and sys.argv[3] else ()
    SCRATCH = os.path.realpath(os.getcwd())
    ALLOWED_READ = tuple(os.path.realpath(p) for p in {sys.prefix, sys.base_prefix, *sys.path} if p)
    requests = os.fdopen(int(sys.argv[1]), "r", encoding="utf-8")
    replies = os.fdopen(int(sys.argv[2]), "w", encoding="utf-8")
    sys.addaudithook(_audit)
    sys.meta_path.insert(0, _Blocker())
    namespace = {"__name__": "__main__"}
    shell = _Shell(namespace)
    namespace["get_ipython"] = lambda: shell
    # IPython puts display() in a kernel's namespace, no import needed; its output is the
    # kernel's business, not the verdict's.
    namespace["display"] = lambda *objects, **options: None
    for line in requests:
        request = json.loads(line)
        del _findings[:]
        if request["op"] == "cell":
            reply = _quietly(lambda: exec(request["source"], namespace))
            reply.pop("value", None)
        else:
            reply = _call(namespace, request["name"], request["args"])
        _loaded_forbidden()
        reply["findings"] = list(_findings)
        replies.write(json.dumps(reply) + "\n")
        replies.flush()


class _Shell:
    """What ``get_ipython()`` gives the student's cells here: the judge turns magics and shell
    escapes into calls of it (as the kernel does). None of them is run, but the body of a cell
    magic that only times or captures Python code, which defines functions like any cell."""

    PYTHON_BODY = ("time", "timeit", "capture", "prun")

    def __init__(self, namespace):
        self.user_ns = namespace

    def run_line_magic(self, *args, **kwargs):
        return None

    def run_cell_magic(self, name, line, cell, *args, **kwargs):
        if name in self.PYTHON_BODY:
            exec(cell, self.user_ns)

    def system(self, *args, **kwargs):
        return None

    def getoutput(self, *args, **kwargs):
        return []


def _call(namespace, name, args):
    func = namespace.get(name)
    if not callable(func):
        defined = [k for k, v in namespace.items() if callable(v) and not k.startswith("_")]
        return {"missing": True, "candidates": difflib.get_close_matches(name, defined, n=3)}
    mine = [decode(a) for a in args]
    reply = _quietly(lambda: func(*mine))
    value = reply.pop("value", None)
    reply["result"] = encode(value)
    # The arguments as the call left them: the judge compares them with what it sent.
    reply["after"] = [encode(a) for a in mine]
    return reply


if __name__ == "__main__":
    main()
