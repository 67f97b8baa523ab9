"""The class server: a class of the course on JupyterHub (``make hub``).

:mod:`.classroom` reads the class list, makes one system account per member, the shared
nbgrader exchange and the instructor's course directory; ``python -m course_tools.hub setup``
(or ``remove``) runs it, and makes the students' Python, the student side alone.
``hub/jupyterhub_config.py`` reads its settings. :mod:`.server_sandbox` is the sandbox a
student's server runs in (it hides the checkout, the instructor's course and the other homes);
:mod:`.exchange` is the instructor's collect on the hub, which takes a submission only from its
claimed student.
"""
