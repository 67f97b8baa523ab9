"""The machinery of the course "Foundations of Robot Motion", kept apart from the library.

``course_tools`` holds what the course needs and the reference library ``modernrobotics_lib``
does not: the exercise declarations and their grading checks, the self-check for self-study, the
scratch nbgrader courses the tests and benchmarks grade in, and the builders that turn the
declarations and the course's text notebooks into ``.ipynb`` files. It may import the library;
the library never imports it.
"""
