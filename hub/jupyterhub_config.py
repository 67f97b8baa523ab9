"""JupyterHub for a class of the course: `make hub` (docs/instructor-guide.md, "A class on
JupyterHub").

Accounts: the members of the class list (hub/class.csv), each a system user made by
``python -m course_tools.hub setup``; every server runs as its own user (the local process
spawner), rooted at that user's private home. The instructor's server has formgrader and Create
Assignment and opens formgrader; the students' have the Assignment List. Both reach the class's
nbgrader exchange (course_tools.hub: where it is).

Authentication (``ROBOT_MOTION_HUB_AUTH``):
  dummy (default): one fixed password for every account, ``ROBOT_MOTION_HUB_PASSWORD`` or a
         random one written to <state>/hub/demo-password; for a demo and the tests, and refused
         unless the hub listens on a loopback address.
  pam:   the system accounts' own passwords (set them with passwd); for a real class.

Listening: ``ROBOT_MOTION_HUB_IP`` (default 127.0.0.1) and ``ROBOT_MOTION_HUB_PORT`` (8000); the
hub's and the proxy's internal ports ``ROBOT_MOTION_HUB_API_PORT`` (8081) and
``ROBOT_MOTION_HUB_PROXY_API_PORT`` (8001), on 127.0.0.1.
"""

import contextlib
import ipaddress
import os
import pwd
import secrets
import sys
from pathlib import Path

from course_tools.hub import classroom as hub
from course_tools.hub import server_sandbox

c = get_config()  # noqa: F821 (provided by JupyterHub when it loads this file)

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
settings = hub.Settings.from_env()
members = hub.read_class(settings.class_list)
teacher = hub.instructor(members)
env = os.environ.get

# -- where it listens ---------------------------------------------------------------------------
ip = env("ROBOT_MOTION_HUB_IP", "127.0.0.1")
c.JupyterHub.ip = ip
c.JupyterHub.port = int(env("ROBOT_MOTION_HUB_PORT", "8000"))
c.JupyterHub.hub_ip = "127.0.0.1"
c.JupyterHub.hub_port = int(env("ROBOT_MOTION_HUB_API_PORT", "8081"))
c.ConfigurableHTTPProxy.api_url = (
    f"http://127.0.0.1:{env('ROBOT_MOTION_HUB_PROXY_API_PORT', '8001')}"
)
c.ConfigurableHTTPProxy.command = [str(ROOT / "node_modules" / ".bin" / "configurable-http-proxy")]

# The hub's own files, readable by root alone (course_tools.hub setup makes the folder).
c.JupyterHub.db_url = f"sqlite:///{settings.hub_dir / 'jupyterhub.sqlite'}"
c.JupyterHub.cookie_secret_file = str(settings.hub_dir / "jupyterhub_cookie_secret")
c.ConfigurableHTTPProxy.pid_file = str(settings.hub_dir / "jupyterhub-proxy.pid")

# -- who may log in -----------------------------------------------------------------------------
for m in members:  # a server runs as its member's account: never as root or a daemon
    with contextlib.suppress(KeyError):
        if pwd.getpwnam(m.username).pw_uid < hub.FIRST_UID:
            sys.exit(f"{m.username!r} of {settings.class_list} is a system account")
c.Authenticator.allowed_users = {m.username for m in members}
c.Authenticator.admin_users = {teacher.username}
auth = env("ROBOT_MOTION_HUB_AUTH", "dummy")
if auth == "dummy":
    if not ipaddress.ip_address(ip).is_loopback:
        sys.exit(
            f"ROBOT_MOTION_HUB_AUTH=dummy gives every account one fixed password: refused on "
            f"{ip}, which is not a loopback address. Use ROBOT_MOTION_HUB_AUTH=pam for a class."
        )
    password = env("ROBOT_MOTION_HUB_PASSWORD")
    if not password:
        stored = settings.hub_dir / "demo-password"
        if not stored.exists():
            stored.touch(mode=0o600)
            stored.write_text(secrets.token_urlsafe(12) + "\n")
        password = stored.read_text().strip()
        print(
            f"Demo hub: log in as any account of {settings.class_list} with the password "
            f"in {stored}",
            flush=True,
        )
    c.JupyterHub.authenticator_class = "dummy"
    c.DummyAuthenticator.password = password
elif auth == "pam":
    c.JupyterHub.authenticator_class = "pam"
else:
    sys.exit(f"ROBOT_MOTION_HUB_AUTH must be dummy or pam, not {auth!r}")

# -- each member's server: their own Unix user, rooted at their home ---------------------------
c.JupyterHub.spawner_class = "localprocess"
server_bin = settings.server_bin()  # the venv, or the bridge to it (course_tools.hub)
c.Spawner.cmd = [str(server_bin / "jupyterhub-singleuser")]
c.Spawner.notebook_dir = "~"
c.Spawner.default_url = "/lab"
# A loaded machine starts JupyterLab slowly: wait for it rather than give up.
c.Spawner.start_timeout = 180
c.Spawner.http_timeout = 120
c.Spawner.environment = {
    "PATH": f"{server_bin}:/usr/local/bin:/usr/bin:/bin",  # nbgrader runs alembic by name
    "ROBOT_MOTION_EXCHANGE": str(settings.exchange),
    "ROBOT_MOTION_COURSE_ID": hub.COURSE_ID,
}


def configure_role(spawner):
    """The instructor's server reads the course's nbgrader configuration and opens formgrader;
    a student's reads the exchange's (hub/jupyter_config/<role>, before the user's own)."""
    name = spawner.user.name
    if name == teacher.username:
        course = Path(pwd.getpwnam(name).pw_dir) / hub.COURSE_DIR
        paths = [HERE / "jupyter_config" / "instructor", course]
        spawner.default_url = "/lab?formgrader=true"
    else:  # the student side alone, in a sandbox that hides the checkout and the course
        paths = [settings.student_config]
        student_bin = settings.student_bin()
        home = Path(pwd.getpwnam(name).pw_dir)
        argv = [str(student_bin / "jupyterhub-singleuser")]
        spawner.cmd = hub.student_server_command(settings, home, argv)
        spawner.environment = {
            **spawner.environment,
            "PATH": f"{student_bin}:/usr/local/bin:/usr/bin:/bin",
        }
    spawner.environment = {
        **spawner.environment,
        "JUPYTER_CONFIG_PATH": os.pathsep.join(str(p) for p in paths),
    }


if warning := server_sandbox.unsandboxed_warning():
    print(warning, file=sys.stderr, flush=True)


c.Spawner.pre_spawn_hook = configure_role
