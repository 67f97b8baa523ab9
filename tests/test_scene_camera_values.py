"""The camera scene of 1.8's three-part problem is the book's Example 3.19 (Figure 3.18): the
declaration's numbers are the example's, and the parts chain to its answer.

The given transforms are those the reading (course/1.8-homogeneous-transformation-matrices.md)
prints for the example; the course's reference values list none for it, so the products are
checked against the values these numbers give exactly (the book prints T_ce rounded to one
decimal: -183.8 and 113.1).
"""

import numpy as np

from course_tools.authoring.exercises import EXERCISES
from course_tools.authoring.exercises import s1_8_homogeneous_transforms as s18

S = 1 / np.sqrt(2)


def test_the_scene_is_the_books_example():
    np.testing.assert_array_equal(
        s18.T_AD, [[0, 0, -1, 400], [0, -1, 0, 50], [-1, 0, 0, 300], [0, 0, 0, 1]]
    )
    np.testing.assert_array_equal(
        s18.T_DB, [[0, 0, -1, 250], [0, -1, 0, -150], [-1, 0, 0, 200], [0, 0, 0, 1]]
    )
    np.testing.assert_array_equal(
        s18.T_DE, [[0, 0, -1, 300], [0, -1, 0, 100], [-1, 0, 0, 120], [0, 0, 0, 1]]
    )
    np.testing.assert_allclose(
        s18.T_BC, [[0, -S, -S, 30], [0, S, -S, -40], [1, 0, 0, 25], [0, 0, 0, 1]], atol=1e-15
    )


def test_the_three_parts_chain_to_the_examples_answer():
    T_ad = s18.frame_from_axes((0, 0, -1), (0, -1, 0), (400, 50, 300))
    np.testing.assert_array_equal(T_ad, s18.T_AD)
    T_ac = s18.hand_in_room(T_ad, s18.T_DB, s18.T_BC)
    np.testing.assert_allclose(
        T_ac, [[0, -S, -S, 230], [0, S, -S, 160], [1, 0, 0, 75], [0, 0, 0, 1]], atol=1e-12
    )
    T_ae = s18.T_AD @ s18.T_DE  # the object in the room: no rotation, at (280, -50, 0)
    np.testing.assert_allclose(
        T_ae, [[1, 0, 0, 280], [0, 1, 0, -50], [0, 0, 1, 0], [0, 0, 0, 1]], atol=1e-12
    )
    T_ce = s18.object_in_hand_frame(T_ac, s18.T_AD, s18.T_DE)
    expected = [
        [0, 0, 1, -75],
        [-S, S, 0, -130 * np.sqrt(2)],
        [-S, -S, 0, 80 * np.sqrt(2)],
        [0, 0, 0, 1],
    ]
    np.testing.assert_allclose(T_ce, expected, atol=1e-12)
    np.testing.assert_allclose(T_ce[1:3, 3], [-183.8, 113.1], atol=0.05)  # as the book rounds


def test_each_part_s_worked_example_is_the_scene_and_states_its_units():
    for name in ("frame_from_axes", "hand_in_room", "object_in_hand_frame"):
        exercise = EXERCISES[name]
        assert exercise.kind == "scene"
        # The figure is drawn once, with part 1; the later parts point back to it.
        assert (exercise.figure is not None) == (name == "frame_from_axes")
        assert ("{{figure}}" in exercise.instructions) == (name == "frame_from_axes")
        assert "Example 3.19 (Figure 3.18)" in exercise.instructions
        assert "centimetres" in exercise.instructions and "millimetre" not in exercise.instructions
    (case,) = EXERCISES["object_in_hand_frame"].cases_of("example")
    np.testing.assert_allclose(case.args[0], s18.T_AD @ s18.T_DB @ s18.T_BC)
