"""Fetch in a class: the student's own copy of a release when the instructor made one.

:class:`PersonalFetch` (``ExchangeFactory.fetch_assignment`` of the students' servers,
hub/jupyter_config/student/nbgrader_config.py) is nbgrader's fetch, from
``personal/<assignment>/<you>/`` of the exchange's course when that folder is there (your
scene, your worked examples: :class:`course_tools.hub.exchange.PersonalRelease` writes it), from
the shared ``outbound/<assignment>/`` otherwise. You are your account, as for ``nbgrader
submit``.
"""

from __future__ import annotations

import os

from nbgrader.exchange.default.fetch_assignment import ExchangeFetchAssignment
from nbgrader.utils import check_mode, get_username

from ..common.exchange_layout import PERSONAL


class PersonalFetch(ExchangeFetchAssignment):
    """nbgrader's fetch, of the student's own copy when there is one."""

    def init_src(self):
        super().init_src()
        own = os.path.join(self.course_path, PERSONAL, self.coursedir.assignment_id, get_username())
        if os.path.isdir(own) and check_mode(own, read=True, execute=True):
            self.src_path = own
            self.log.info("Your own copy of %s", self.coursedir.assignment_id)
