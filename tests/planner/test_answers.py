"""Answer normalisation: what the benchmark counts as the same answer."""

from __future__ import annotations

import pytest

from ecqa.planner.answers import answers_match, format_names, normalise_answer, not_found


@pytest.mark.parametrize("a, b", [
    ("cup, plate", "plate, cup"), ("The plate and a cup.", "cup, plate"), ("Three", "3"), ("Yes.", "yes"),
    ("  Living Room ", "living room"), ("the hobbit", "The Hobbit!"), ("nope", "no"),
])
def test_same(a, b):
    assert answers_match(a, b)


@pytest.mark.parametrize("a, b", [("cup", "cup, plate"), ("3", "4"), ("yes", "no"), ("red", "dark red"),
                                  ("nothing", "cup")])
def test_different(a, b):
    assert not answers_match(a, b)


def test_formats_are_the_dataset_s():
    assert format_names(["plate", "cup", "cup"]) == "cup, plate"
    assert format_names([]) == "nothing"
    assert normalise_answer("nothing") == "nothing"
    assert not_found("piano", ["kitchen", "sofa"]) == "I could not find the piano (searched: kitchen, sofa)"
