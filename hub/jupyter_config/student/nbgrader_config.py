"""nbgrader in a student's server on the hub: the class's exchange and course id, which
hub/jupyterhub_config.py passes to every server in its environment. Fetched assignments and
feedback go into the student's home, the server's root."""

import os

c = get_config()  # noqa: F821 (provided by nbgrader when it loads this file)

c.Exchange.root = os.environ.get("ROBOT_MOTION_EXCHANGE", "/srv/robot-motion-hub/exchange")
c.CourseDirectory.course_id = os.environ.get("ROBOT_MOTION_COURSE_ID", "robot-motion")
# Fetch takes the student's own copy of a release (their numbers), else the shared one.
c.ExchangeFactory.fetch_assignment = "course_tools.student.fetch.PersonalFetch"

# `nbgrader validate` says that only the visible tests ran (course_tools/student/lab_validate.py).
from course_tools.student.lab_validate import CLASS_HINT, install_honest_cli  # noqa: E402

install_honest_cli(CLASS_HINT)
