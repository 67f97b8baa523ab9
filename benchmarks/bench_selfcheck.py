"""How long a learner waits for the self-check and for the Validate button, before and after
the cached in-process self-check (issue 18), on this machine.

    .venv/bin/python benchmarks/bench_selfcheck.py [--repeat N] [--skip-old] [--skip-lab]
        [--skip-browser]

Prints, in one run, for a solved and a blank (released) notebook of 1.7 and of 1.9:

* the self-check as a learner runs it, ``python -m course_tools.student.selfcheck NB`` (a new
  process, its wall time): the pipeline of 0.1.x ("old": a new scratch course, then ``nbgrader
  generate_assignment`` and ``nbgrader autograde`` as commands, kept behind ``--pipeline
  subprocess``, run with the rfc3987_syntax stand-in off as before), the cached in-process
  pipeline on an empty cache ("cold": builds the course copy and generates the assignment) and
  on a filled one ("warm", the median of ``--repeat`` runs);
* the Validate button's round trip: a student JupyterLab server started as ``make lab`` does,
  ``POST /assignments/validate`` timed from request to reply (the self-check process and
  nbgrader's static checks; the cache warm), and the button clicked in JupyterLab in Debian's
  headless chromium, timed from the click to nbgrader's dialog with the result (not with
  ``--skip-browser``);
* the import time of the self-check entry point, before (``COURSE_TOOLS_EAGER_IMPORTS=1``:
  jsonschema's eager rfc3987_syntax) and after (the lazy stand-in): ``python -X importtime``,
  the sum of the top-level cumulative times, for ``import course_tools.student.selfcheck`` and for
  everything a warm self-check imports.

Nothing in the repository or in the user's cache is written: every cache is a temporary folder.
The machine's load average is printed at the start and at the end: on a shared 2-core machine
the absolute times vary from run to run; compare the columns of one run.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import secrets
import shutil
import socket
import statistics
import subprocess
import sys
import tempfile
import time
import urllib.parse
import urllib.request
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = [
    ("1.7 solved", "solutions/1.7-exponential-coordinates/exponential_coordinates.ipynb"),
    ("1.7 blank", "exercises/1.7-exponential-coordinates/exponential_coordinates.ipynb"),
    ("1.9 solved", "solutions/1.9-twists-and-wrenches/twists_and_wrenches.ipynb"),
    ("1.9 blank", "exercises/1.9-twists-and-wrenches/twists_and_wrenches.ipynb"),
]
EXPECTED = {"solved": 0, "blank": 1}  # the self-check's exit status


def load() -> str:
    return " / ".join(f"{x:.2f}" for x in os.getloadavg())


def selfcheck(notebook: str, cache: Path, *args: str, eager: bool = False) -> float:
    """Wall time of one ``python -m course_tools.student.selfcheck`` process; checks its exit
    status."""
    env = {**os.environ, "ROBOT_MOTION_SELFCHECK_CACHE": str(cache)}
    env["COURSE_TOOLS_EAGER_IMPORTS"] = "1" if eager else "0"
    start = time.perf_counter()
    proc = subprocess.run(
        [sys.executable, "-m", "course_tools.student.selfcheck", notebook, *args],
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
        check=False,
    )
    took = time.perf_counter() - start
    expected = EXPECTED["solved" if notebook.startswith("solutions/") else "blank"]
    if proc.returncode != expected:
        raise SystemExit(f"self-check of {notebook} exited {proc.returncode}:\n{proc.stderr}")
    return took


def selfcheck_rows(repeat: int, skip_old: bool, tmp: Path) -> dict[str, dict[str, float]]:
    rows: dict[str, dict[str, float]] = {}
    warm_cache = tmp / "warm-cache"
    for label, nb in NOTEBOOKS:
        row = rows[label] = {}
        if not skip_old:
            row["old"] = selfcheck(nb, tmp / "unused", "--pipeline", "subprocess", eager=True)
        cold = Path(tempfile.mkdtemp(prefix="cold-", dir=tmp))
        row["cold"] = selfcheck(nb, cold)
        selfcheck(nb, warm_cache)  # fills the warm cache (not timed)
        row["warm"] = statistics.median(selfcheck(nb, warm_cache) for _ in range(repeat))
        print(f"  {label}: {', '.join(f'{k} {v:.2f} s' for k, v in row.items())}", flush=True)
    return rows


# -- Validate through the lab's handler --------------------------------------------------------


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def validate_rows(repeat: int, tmp: Path, browser: bool) -> dict[str, tuple]:
    """The Validate round trip per notebook (median of ``repeat``), through a student server:
    (through its handler, clicked in a browser or None)."""
    from course_tools.student import workspace

    work = tmp / "my-work"
    workspace.sync(ROOT, work)
    for label, nb in NOTEBOOKS:  # the solved copies, where a learner's would be
        if label.endswith("solved"):
            dest = work / "solved" / Path(nb).name
            dest.parent.mkdir(exist_ok=True)
            shutil.copyfile(ROOT / nb, dest)
    port, token = _free_port(), secrets.token_hex(16)
    srv = workspace.server(
        "student", ROOT, work, port=port, token=token, open_browser=False, state_dir=tmp / "lab"
    )
    env = {**srv.env, "ROBOT_MOTION_SELFCHECK_CACHE": str(tmp / "warm-cache")}
    log = tmp / "server.log"
    with open(log, "w") as out:
        proc = subprocess.Popen(srv.argv, env=env, cwd=srv.cwd, stdout=out, stderr=out)
    base = f"http://127.0.0.1:{port}"
    headers = {"Authorization": f"token {token}"}
    try:
        deadline = time.monotonic() + 90
        while True:
            try:
                urllib.request.urlopen(
                    urllib.request.Request(f"{base}/api/status", headers=headers), timeout=5
                ).read()
                break
            except OSError:
                if proc.poll() is not None or time.monotonic() > deadline:
                    raise SystemExit(
                        f"JupyterLab did not start:\n{log.read_text()[-3000:]}"
                    ) from None
                time.sleep(0.5)
        rows, paths = {}, {}
        for label, nb in NOTEBOOKS:
            rel = f"solved/{Path(nb).name}" if label.endswith("solved") else nb
            paths[label] = rel
            body = urllib.parse.urlencode({"path": rel}).encode()
            times = []
            for _ in range(repeat):
                request = urllib.request.Request(
                    f"{base}/assignments/validate", data=body, headers=headers
                )
                start = time.perf_counter()
                with urllib.request.urlopen(request, timeout=300) as r:
                    reply = json.loads(r.read())
                times.append(time.perf_counter() - start)
                full = reply.get("success") is True and reply.get("value") == {}
                if not reply.get("success") or full != label.endswith("solved"):
                    raise SystemExit(f"Validate of {rel} replied {str(reply)[:500]}")
            rows[label] = statistics.median(times)
            print(f"  Validate {label}: {rows[label]:.2f} s", flush=True)
        clicks = browser_rows(base, token, paths, repeat) if browser else {}
        return {label: (rows[label], clicks.get(label)) for label in rows}
    finally:
        workspace.stop(proc)


CHROMIUM = os.environ.get("CHROMIUM", "/usr/bin/chromium")


def browser_rows(base: str, token: str, paths: dict[str, str], repeat: int) -> dict[str, float]:
    """The Validate button clicked in JupyterLab in Debian's headless chromium (the recipe of
    the browser tests): seconds from the click to nbgrader's dialog with the result, median of
    ``repeat``, the notebook open and its kernel idle, as when a learner presses it."""
    from playwright.sync_api import sync_playwright

    rows = {}
    with sync_playwright() as p:
        browser = p.chromium.launch(
            executable_path=CHROMIUM,
            headless=True,
            args=["--no-sandbox", "--disable-dev-shm-usage", "--disable-gpu"],
        )
        page = browser.new_page(viewport={"width": 1400, "height": 1000})
        for label, rel in paths.items():
            page.goto(f"{base}/lab/tree/{rel}?reset&token={token}")
            panel = page.locator(".jp-NotebookPanel:not(.lm-mod-hidden)")
            panel.locator(".jp-MarkdownOutput").first.wait_for(timeout=120_000)
            _wait_for_idle_kernels(base, token)
            times = []
            for _ in range(repeat):
                start = time.perf_counter()
                panel.locator(".jp-Toolbar :text-is('Validate')").click()
                dialog = page.locator(".jp-Dialog")
                dialog.wait_for(timeout=300_000)
                times.append(time.perf_counter() - start)
                page.locator(".jp-Dialog .jp-mod-accept").click()
                dialog.wait_for(state="detached")
            rows[label] = statistics.median(times)
            print(f"  Validate in the browser {label}: {rows[label]:.2f} s", flush=True)
        browser.close()
    return rows


def _wait_for_idle_kernels(base: str, token: str, timeout: float = 120) -> None:
    """Until every kernel of the server is started and idle (the notebook's own kernel starts
    when it opens)."""
    deadline = time.monotonic() + timeout
    request = urllib.request.Request(
        f"{base}/api/kernels", headers={"Authorization": f"token {token}"}
    )
    while time.monotonic() < deadline:
        kernels = json.loads(urllib.request.urlopen(request, timeout=10).read())
        if kernels and all(k.get("execution_state") == "idle" for k in kernels):
            return
        time.sleep(0.2)
    raise SystemExit(f"the kernels did not become idle: {kernels}")


# -- import time -------------------------------------------------------------------------------

LINE = re.compile(r"^import time:\s+(\d+) \|\s+(\d+) \|( *)(\S+)")


def importtime(args: list[str], eager: bool, cache: Path) -> tuple[float, float]:
    """(sum of top-level cumulative import times, rfc3987_syntax's cumulative), in seconds."""
    env = {**os.environ, "ROBOT_MOTION_SELFCHECK_CACHE": str(cache)}
    env["COURSE_TOOLS_EAGER_IMPORTS"] = "1" if eager else "0"
    proc = subprocess.run(
        [sys.executable, "-X", "importtime", *args],
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
        check=False,
    )
    total = rfc = 0.0
    for line in proc.stderr.splitlines():
        m = LINE.match(line)
        if not m:
            continue
        cumulative, indent, name = int(m.group(2)) / 1e6, len(m.group(3)), m.group(4)
        if indent == 1:  # a top-level import (its nested ones are indented further)
            total += cumulative
        if name == "rfc3987_syntax":
            rfc = max(rfc, cumulative)
    return total, rfc


def import_rows(tmp: Path, repeat: int) -> dict[str, tuple]:
    nb = NOTEBOOKS[0][1]
    selfcheck(nb, tmp / "warm-cache")  # warm
    cases = {
        "import course_tools.student.selfcheck": ["-c", "import course_tools.student.selfcheck"],
        "a warm self-check (1.7 solved), all it imports": [
            "-m",
            "course_tools.student.selfcheck",
            nb,
        ],
    }
    rows = {}
    for what, args in cases.items():
        runs = {
            eager: min(
                (importtime(args, eager, tmp / "warm-cache") for _ in range(repeat)),
                key=lambda r: r[0],
            )
            for eager in (True, False)
        }
        rows[what] = (runs[True], runs[False])
    return rows


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3, help="warm runs per notebook (median)")
    parser.add_argument("--skip-old", action="store_true", help="not the 0.1.x pipeline (80 s)")
    parser.add_argument("--skip-lab", action="store_true", help="not the Validate round trip")
    parser.add_argument(
        "--skip-browser", action="store_true", help="Validate through the handler only"
    )
    args = parser.parse_args(argv)
    print(f"load average at start (1/5/15 min): {load()} on {os.cpu_count()} cores\n")
    with tempfile.TemporaryDirectory(prefix="bench-selfcheck-") as tmpdir:
        tmp = Path(tmpdir)
        checks = selfcheck_rows(args.repeat, args.skip_old, tmp)
        lab = {} if args.skip_lab else validate_rows(args.repeat, tmp, not args.skip_browser)
        imports = import_rows(tmp, args.repeat)
    print(
        "\n| notebook | old pipeline (s) | cold cache (s) | warm cache (s) | old / warm | "
        "Validate through the handler (s) | Validate clicked in the browser (s) |"
        "\n|---|---|---|---|---|---|---|"
    )
    for label, _ in NOTEBOOKS:
        row = checks[label]
        old = f"{row['old']:.2f}" if "old" in row else "-"
        ratio = f"{row['old'] / row['warm']:.1f}x" if "old" in row else "-"
        handler, click = lab.get(label, (None, None))
        valid = [f"{t:.2f}" if t is not None else "not run" for t in (handler, click)]
        print(
            f"| {label} | {old} | {row['cold']:.2f} | {row['warm']:.2f} | {ratio} | "
            f"{valid[0]} | {valid[1]} |"
        )
    print(
        "\n| imports (`python -X importtime`, sum of top-level cumulative, best of "
        f"{args.repeat}) | before (s) | after (s) | rfc3987_syntax before / after (s) |"
        "\n|---|---|---|---|"
    )
    for what, ((before, rfc_before), (after, rfc_after)) in imports.items():
        print(f"| {what} | {before:.2f} | {after:.2f} | {rfc_before:.2f} / {rfc_after:.2f} |")
    print(f"\nload average at the end (1/5/15 min): {load()}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
