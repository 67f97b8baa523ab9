# The single-user image of the course for Zero to JupyterHub (deploy/README.md): JupyterLab with
# nbgrader's extensions, the course's tools and its grader. Build it from the repository root:
#
#   docker build -f deploy/Dockerfile -t robot-motion-course:0.2.0 .
#
# A Jupyter Docker Stacks base (user jovyan, JupyterLab, jupyterhub-singleuser) on Python 3.11,
# which nbgrader 0.9.6 needs at least.
FROM quay.io/jupyter/minimal-notebook:python-3.11

USER root
# bubblewrap, the grader's sandbox (docs/judge.md), as `make system-packages` installs it. In a
# pod it works only where the cluster allows user namespaces (deploy/README.md); without them
# grading runs with the limits alone and logs NOT SANDBOXED.
RUN apt-get update \
 && apt-get install -y --no-install-recommends bubblewrap \
 && rm -rf /var/lib/apt/lists/*

# The course's package and configuration, at /opt/robot-motion.
WORKDIR /opt/robot-motion
COPY pyproject.toml README.md LICENSE nbgrader_config.py ./
COPY modernrobotics_lib/ modernrobotics_lib/
COPY course_tools/ course_tools/
# The per-role Jupyter configuration of the course's JupyterHub (make hub): the students' servers
# without formgrader and with the Assignment List, the instructor's with formgrader.
COPY hub/jupyter_config/ hub/jupyter_config/
RUN chown -R "${NB_UID}:${NB_GID}" /opt/robot-motion

USER ${NB_UID}
# The project's own install (Makefile: pip install -e ".[dev]"), with the course extra only.
# Editable, as the Makefile's: a plain wheel of this pyproject.toml leaves out the data files of
# course_tools (templates/offline_feedback, checked in deploy/README.md). An editable install
# writes no bytecode for the course's packages: compiled here, once, as the Makefile does.
RUN python -m pip install --no-cache-dir -e ".[course]" \
    && python -m compileall -q course_tools modernrobotics_lib

WORKDIR /home/jovyan
