"""The machinery of the course "Foundations of Robot Motion", kept apart from the library.

``course_tools`` holds what the course needs and the reference library ``modernrobotics_lib`` does
not, one subpackage for each who runs it:

- :mod:`.student`: what a student's JupyterLab runs: the checks the test cells call, the workspace,
  the Validate handler and the self-check for self-study;
- :mod:`.grading`: what the instructor's grader runs: the judge and its sandbox, nbgrader's
  preprocessors, the sandboxed kernel, the class workers, the integrity report and the class report;
- :mod:`.hub`: the class server: accounts, exchange and course directory for JupyterHub;
- :mod:`.authoring`: what authors run: the exercise declarations (references, cases, mistakes), the
  notebook builders and the banks of student implementations;
- :mod:`.checking` and :mod:`.common`, shared by all of them and holding no answer: how a
  returned value is checked and a failure worded, reading nbgrader's cell metadata, scratch nbgrader
  courses, the old spellings.

The borders (``tests/test_module_borders.py``): the library never imports this package; the
student side never imports the grading side, the hub or authoring's builders; the shared
subpackages import no audience's. Old module names of 0.2.0 keep working for a while
(:mod:`.common.deprecations`).
"""

from .common.deprecations import install_module_aliases

install_module_aliases()
