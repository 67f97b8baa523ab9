# The single-user images of the course for Zero to JupyterHub (deploy/README.md), two targets of
# this file. Build them from the repository root:
#
#   docker build -f deploy/Dockerfile --target student -t robot-motion-student:0.2.0 .
#   docker build -f deploy/Dockerfile --target instructor -t robot-motion-instructor:0.2.0 .
#
# student: JupyterLab with nbgrader's Assignment List, the library and the student side of the
#   course machinery alone (course_tools' student/, checking/, common/: the visible checks read
#   the release's example_checks.json), no declaration, reference solution or grader, as the
#   hub's students get (course_tools.hub.classroom.STUDENT_SIDE; tests/test_deploy.py).
# instructor: the student image with the whole course machinery and its nbgrader configuration,
#   for the instructors' pods (formgrader) and the autograding Job.
#
# A Jupyter Docker Stacks base (user jovyan, JupyterLab, jupyterhub-singleuser) on Python 3.11,
# which nbgrader 0.9.6 needs at least.
FROM quay.io/jupyter/minimal-notebook:python-3.11 AS student

# The library and the student side of the course, at /opt/robot-motion.
WORKDIR /opt/robot-motion
COPY pyproject.toml README.md LICENSE ./
COPY modernrobotics_lib/ modernrobotics_lib/
COPY course_tools/__init__.py course_tools/
COPY course_tools/common/ course_tools/common/
COPY course_tools/checking/ course_tools/checking/
COPY course_tools/student/ course_tools/student/
# The per-role Jupyter configuration of the course's JupyterHub (make hub): the students' servers
# without formgrader and with the Assignment List, the instructor's with formgrader.
COPY hub/jupyter_config/ hub/jupyter_config/
RUN chown -R "${NB_UID}:${NB_GID}" /opt/robot-motion

USER ${NB_UID}
# The project's own install (Makefile: pip install -e ".[dev]"), with the course extra only.
# Editable, as the Makefile's: a plain wheel of this pyproject.toml leaves out the data files of
# course_tools (grading/templates/offline_feedback, checked in deploy/README.md). An editable
# install writes no bytecode for the course's packages: compiled here, once, as the Makefile does.
RUN python -m pip install --no-cache-dir -e ".[course]" \
    && python -m compileall -q course_tools modernrobotics_lib

WORKDIR /home/jovyan


FROM student AS instructor

USER root
# bubblewrap, the grader's sandbox (docs/judge.md), as `make system-packages` installs it. In a
# pod it works only where the cluster allows user namespaces (deploy/README.md); without them
# grading runs with the limits alone and logs NOT SANDBOXED.
RUN apt-get update \
 && apt-get install -y --no-install-recommends bubblewrap \
 && rm -rf /var/lib/apt/lists/*
# The rest of the course machinery (the grader, the declarations) and its nbgrader configuration:
# the editable install above finds the new subpackages where it points.
WORKDIR /opt/robot-motion
COPY nbgrader_config.py ./
COPY course_tools/ course_tools/
RUN chown -R "${NB_UID}:${NB_GID}" /opt/robot-motion

USER ${NB_UID}
RUN python -m compileall -q course_tools

WORKDIR /home/jovyan
