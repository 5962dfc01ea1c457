"""ecqa.readings: the registry, selection by name, and what every reading must hold."""

from __future__ import annotations

import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from ecqa.readings import bind


def test_the_served_checks_leave_every_gold_pattern_alone():
    """A check that fires on a gold pattern would redo a right answer: none of the place and
    target checks does on the regression set or ``human_dev`` (``human_test`` is not looked at). The level check is left out: two ``human_dev`` labels put a name at another level than the
    lexicon's (``V4 lamp`` on a bedside table, a hob's ``V3 ring``)."""
    import json

    from conftest import REPO

    from ecqa.lexicon import load_lexicon
    from ecqa.prompts import normalize_question

    lexicon, root = load_lexicon(), REPO / "data" / "eval"
    rows = [json.loads(line) for name in ("regression.jsonl", "human.jsonl") for line in open(root / name)]
    rows = [r for r in rows if r.get("split") != "human_test"]
    assert len(rows) > 900
    for r in rows:
        checks = bind(normalize_question(r["question"]), lexicon)
        del checks["level"]
        assert {name: check(r["pattern"]) for name, check in checks.items()} == dict.fromkeys(checks), r["id"]


_FUZZ_WORDS = ["is", "are", "the", "with", "how", "many", "mnay", "what", "time", "does", "say", "on", "off", "open",
               "red", "box", "lid", "christmas", "lights", "man", "hat", "sitting", "kitchen", "upstairs", "where",
               "there", "a", "of", "or", "colour", "gold", "in", "?"]
_FUZZ_NAMES = st.lists(st.sampled_from(_FUZZ_WORDS[:-1]), min_size=1, max_size=2).map(" ".join)


@given(st.lists(st.sampled_from(_FUZZ_WORDS), max_size=12),
       st.lists(st.tuples(st.integers(1, 4), _FUZZ_NAMES, st.lists(_FUZZ_NAMES, max_size=2)), min_size=1, max_size=4),
       st.sampled_from(["A state", "A color", "A count", "A writing", "V1 ?", "V4 ? (on)"]))
@example(["is", "with", "the", "door", "open"], [(3, "is", [])], "A state")  # the one-word start once raised
@settings(max_examples=300, deadline=None)
def test_no_check_raises_on_any_question_and_answer(question, nodes, target):
    """The checks run on every served answer: a question of any words (a one-word start, "with"
    at the end, a misspelt "many") and an answer of any names (a node named "is") give a Redo
    inside the answer or None, never an exception (a 500)."""
    from ecqa.lexicon import load_lexicon
    from ecqa.pattern import Node, is_valid

    text = " > ".join([*(Node(level, name, tuple(quals)).to_text() for level, name, quals in sorted(nodes)), target])
    if not is_valid(text):  # a query at a level rule 2 forbids after these nodes
        text = text.rsplit(" > ", 1)[0] + " > A state"
    for name, check in bind(" ".join(question), load_lexicon()).items():
        redo = check(text)
        assert redo is None or 0 <= redo.pos <= len(text), (name, text)


def test_select_names_readings_in_the_order_they_run_and_refuses_an_unknown_one():
    from ecqa.readings import NAMES, label, select

    assert select("all") == NAMES and select("none") == ()
    assert select("level, place") == select(["place", "level"]) == ("place", "level")  # the registry's order
    assert select("-tested,-anchor") == tuple(n for n in NAMES if n not in ("tested", "anchor"))
    assert [label(select(s)) for s in ("all", "none", "place,level", "-tested", "query level")] == \
        ["all", "none", "place+level", "no-tested", "query-level"]
    for spec in ("all", "none", "place,level", "-tested"):  # its own result selects the same
        assert select(select(spec)) == select(spec)
    for bad, message in (("plce", "unknown 'plce'"), ("place,-level", "both names"), (" , ", "empty")):
        with pytest.raises(ValueError, match=message):
            select(bad)


def test_bind_gives_the_readings_chosen_of_one_question():
    from ecqa.lexicon import load_lexicon
    from ecqa.readings import NAMES

    lexicon = load_lexicon()
    assert tuple(bind("is the door open upstairs", lexicon)) == NAMES
    some = bind("is the door open upstairs", lexicon, ("level", "place"))
    assert list(some) == ["place", "level"]
    assert some["place"]("V3 door > A state") is not None and some["level"]("V3 door > A state") is None


def test_the_readings_import_nothing_of_the_engine():
    """Settings, metrics and tests import the readings alone: no llama_cpp, numpy or ctypes."""
    import subprocess
    import sys

    code = ("import sys, ecqa.readings; "
            "print(sorted(m for m in ('llama_cpp', 'numpy', 'ctypes', 'ecqa.decoding') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"


def _examples():
    from ecqa.readings import READINGS

    return [(r.name, *example) for r in READINGS for example in r.examples]


@pytest.mark.parametrize("name, question, answer, redone", _examples(),
                         ids=[f"{e[0]}:{e[1]}" for e in _examples()])
def test_each_reading_on_its_examples_and_non_examples(name, question, answer, redone):
    """Each reading's own examples (READINGS): the answer up to and with its fix, or left alone."""
    from ecqa.lexicon import load_lexicon

    redo = bind(question, load_lexicon(), (name,))[name](answer)
    assert (None if redo is None else answer[:redo.pos] + redo.text) == redone


def test_every_reading_has_an_example_and_a_non_example():
    from ecqa.readings import READINGS

    for r in READINGS:
        assert any(e[2] is not None for e in r.examples) and any(e[2] is None for e in r.examples), r.name
