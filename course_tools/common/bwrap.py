"""Whether the grader's sandbox, Debian's bubblewrap (``bwrap``), works here, and the warning
shown where it does not (read by the grading side's sandbox and by the self-check)."""

from __future__ import annotations

import functools
import shutil
import subprocess

#: The system folders a sandboxed process sees, read-only, where they exist (the grader's
#: sandbox and a hub student's server alike).
SYSTEM_DIRS = ("/usr", "/lib", "/lib32", "/lib64", "/bin", "/sbin", "/etc")


@functools.cache
def bwrap_works() -> bool:
    """Whether bubblewrap is installed and can create the namespaces it needs here."""
    bwrap = shutil.which("bwrap")
    if bwrap is None:
        return False
    probe = [bwrap, "--unshare-all", "--die-with-parent", "--ro-bind", "/", "/", "true"]
    try:
        return subprocess.run(probe, capture_output=True, timeout=10, check=False).returncode == 0
    except (OSError, subprocess.SubprocessError):
        return False


#: The loud warning where grading is not sandboxed.
NOT_SANDBOXED = (
    "NOT SANDBOXED: bubblewrap (bwrap) is missing or cannot create namespaces here, so "
    "student code runs with resource limits only: it can read files this user can read "
    "and reach the network. Install bubblewrap on Linux (apt-get install bubblewrap)."
)
