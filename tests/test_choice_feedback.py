"""A choice task cannot be solved by reading its feedback instead of the course.

A choice task's answer is one of a few strings per item. Were its failure message to show the
expected option (or name it in a mistake's text or a case's note), a student returning a
constant would read every answer off a few self-check runs. Here a student plays that game:
starting from a constant, after each run of every part (check_part, as the self-check runs
them) it changes only the item each failing part's message shows, and picks its next guess
for that item among the options not yet shown wrong there.

- The *blind* player knows only what the message must say to teach: which item is wrong, with
  its received option. It picks at random among the options left.
- A *reader* also reads the words: the options the message mentions, which it tries first (a
  message that names the answer), or last (one that names options it need not try).

The messages mention no option but the received one outside the item's own input, and no reader
needs fewer runs on average than the blind player (same seeds, same random order where the
words give nothing). The literal alternative, pass/fail per part and not even the item, would
cost about k^n / 2 runs for a part of n items of k options: no feedback that names the wrong
item can match that, and with two options naming it gives its answer away.
"""

from __future__ import annotations

import functools
import re
from collections import defaultdict
from statistics import mean

import numpy as np
import pytest

from course_tools.authoring.exercises import EXERCISES
from course_tools.checking.messages import MISTAKE, MISTAKES
from course_tools.checking.model import Case, Exercise
from course_tools.checking.parts import check_part

CHOICE = sorted(name for name, e in EXERCISES.items() if e.output.kind == "choice")
SEEDS = range(6)
#: More runs than any of these tasks needs by guessing item after item (13 options, 12 items).
MAX_RUNS = 200
READERS = ("mentioned first", "mentioned last")


def mentions(text: str, options: tuple[str, ...]) -> list[str]:
    """The options ``text`` mentions, in order of first mention. An option inside a longer one
    ("S^1" in "R^2 x S^1") or inside a word ("one" in "none", "holonomic" in "nonholonomic")
    is not mentioned; a word option ("one", "lower bound") is matched in any case, and ω_s is
    "omega_s"."""
    text = text.replace("ω_", "omega_")  # the options "omega_s", "omega_b" as the text writes them
    taken: list[tuple[int, int]] = []
    found: list[tuple[int, str]] = []
    for option in sorted(options, key=len, reverse=True):
        flags = re.IGNORECASE if re.fullmatch(r"[a-z ]+", option) else 0
        for m in re.finditer(rf"(?<![\w^]){re.escape(option)}(?![\w^])", text, flags):
            if not any(m.start() < end and start < m.end() for start, end in taken):
                taken.append(m.span())
                found.append((m.start(), option))
    return list(dict.fromkeys(option for _, option in sorted(found)))


def item_of(message: str) -> str:
    """The item a message shows: its input block, as :func:`inputs_text` writes it."""
    lines = message.splitlines()
    start = lines.index("input:")
    end = start + 1
    while end < len(lines) and lines[end].startswith("  "):
        end += 1
    return "\n".join(lines[start:end])


def feedback_words(exercise: Exercise, message: str) -> str:
    """What a message says beyond the item and the received option: the case's note, the
    named mistakes, anything else, without the check's own frame."""
    item = item_of(message)
    text = message.replace(item, "")
    text = re.sub(r"(?m)^received: .*$", "", text)
    text = re.sub(
        rf"^{re.escape(exercise.signature)} fails \d+ of \d+ \w+ cases; case \d+", "", text
    )
    text = re.sub(r"\((it|each) explains \d+ of the \d+ failing cases\)", "", text)
    return text.replace(MISTAKES, "").replace(MISTAKE, "")


def key(args: tuple) -> tuple:
    """An item by value, cheaper to compute than its input text (the player's every call)."""
    return tuple((np.shape(a), np.asarray(a).tobytes()) for a in args)


@functools.cache
def items(name: str, part: str) -> tuple[tuple, ...]:
    """The :func:`key` of each case of a part, in order: a message's "case N" is the item (its
    input as printed may not tell two items apart, e.g. points 1e-7 apart)."""
    return tuple(key(case.args) for case in EXERCISES[name].cases_of(part))


#: check_part's result for (exercise, part, the answers on the part's items): it is deterministic,
#: so the games share the runs of the states they have in common.
RUNS: dict[tuple, object] = {}


class Player:
    """A student who changes only the items the messages show wrong (see the module)."""

    def __init__(self, exercise: Exercise, start: str, seed: int, reader: str | None):
        self.exercise, self.start, self.reader = exercise, start, reader
        self.rng = np.random.default_rng(seed)
        self.answers: dict[tuple, str] = defaultdict(lambda: start)
        self.wrong: dict[tuple, set[str]] = defaultdict(set)
        self.seen: list[tuple[Case, str, str]] = []  # (the case shown, received, message)

    def student(self, *args):
        return self.answers[key(args)]

    def play(self) -> int:
        for runs in range(1, MAX_RUNS + 1):
            played = dict(self.answers)  # an item may be shown by two parts of one run
            results = [self.run(part) for part in self.exercise.parts]
            if all(r.passed for r in results):
                return runs
            for part, result in zip(self.exercise.parts, results):
                self.learn(part, result, played)
        raise AssertionError(f"{self.exercise.name}: no full marks in {MAX_RUNS} runs")

    def run(self, part: str):
        """check_part on the player's answers (see :data:`RUNS`)."""
        name = self.exercise.name
        state = (name, part, tuple(self.answers[item] for item in items(name, part)))
        if state not in RUNS:
            RUNS[state] = check_part(self.exercise, self.student, part)
        return RUNS[state]

    def learn(self, part: str, result, played: dict[tuple, str]) -> None:
        if result.passed:
            return
        index = int(re.search(r"; case (\d+)", result.message)[1]) - 1
        item = items(self.exercise.name, part)[index]
        received = played.get(item, self.start)
        self.seen.append((self.exercise.cases_of(part)[index], received, result.message))
        self.wrong[item].add(received)
        left = [o for o in self.exercise.output.options if o not in self.wrong[item]]
        order = [left[i] for i in self.rng.permutation(len(left))]
        words = mentions(feedback_words(self.exercise, result.message), tuple(left))
        self.answers[item] = min(order, key=lambda o: self.rank(o, words))

    def rank(self, option: str, words: list[str]) -> int:
        """0 for what the reader tries first; the blind player ranks every option alike."""
        if self.reader == "mentioned first":
            return 0 if option in words else 1
        if self.reader == "mentioned last":
            return 1 if option in words else 0
        return 0


@functools.cache
def games(name: str, reader: str | None) -> tuple[Player, ...]:
    exercise = EXERCISES[name]
    players = []
    for start in exercise.output.options:
        for seed in SEEDS:
            player = Player(exercise, start, seed, reader)
            player.runs = player.play()
            players.append(player)
    return tuple(players)


def test_the_choice_tasks_are_found():
    assert {"grubler_verdict", "multiplication_side", "count_logs"} <= set(CHOICE)


@pytest.mark.parametrize("name", CHOICE)
def test_a_message_mentions_no_option_but_the_received_one(name):
    # Not the expected one (which would give it away), nor another wrong one (which would
    # rule it out unseen). The item's own input may name options: it is the question.
    exercise = EXERCISES[name]
    for player in games(name, None):
        for case, received, message in player.seen:
            expected = exercise.reference(*case.args)
            said = mentions(feedback_words(exercise, message), exercise.output.options)
            assert set(said) <= {received}, (said, expected, message)
            assert f"expected: {expected!r}" not in message


@pytest.mark.parametrize("name", CHOICE)
@pytest.mark.parametrize("reader", READERS)
def test_reading_the_feedback_saves_no_runs(name, reader):
    blind = mean(p.runs for p in games(name, None))
    read = mean(p.runs for p in games(name, reader))
    assert read >= blind, f"{name}: a reader ({reader}) needs {read:.2f} runs, blind {blind:.2f}"


def test_the_mention_finder_knows_options_inside_others():
    options = ("R^2", "S^1", "R^2 x S^1", "one", "none", "holonomic", "nonholonomic")
    assert mentions("the plane R^2 x S^1, none", options) == ["R^2 x S^1", "none"]
    assert mentions("nonholonomic; One of R^2", options) == ["nonholonomic", "one", "R^2"]
    assert mentions("someone sees S^1's", options) == ["S^1"]
