"""Where the class's exchange keeps what beyond nbgrader's own folders: the one name the
instructor's release (:class:`course_tools.hub.exchange.PersonalRelease`) and the students'
fetch (:class:`course_tools.student.fetch.PersonalFetch`) must agree on."""

#: The folder of the exchange's course holding each student's own copy of a release:
#: ``<exchange>/<course>/personal/<assignment>/<student>/``.
PERSONAL = "personal"
