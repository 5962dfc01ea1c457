"""The readings: what the served parser checks a finished pattern against, the contract's rules that
the lexicon or the question settles without the model (``readings: all``, the server's default).

A 135M parser chooses a node's level before its name and sometimes breaks a rule that its answer
can be checked against: a name it knows at the wrong level, a storey the question names left out,
the value a yes/no question tests kept as a qualifier. Each reading is a function
``(answer text, what it needs) -> Redo | None``; :data:`READINGS` binds each to one question
(:class:`~ecqa.readings.question.Question`, analysed once) and the lexicon, in the order
``ecqa.decoding.loop.relevel`` tries them: coarse to fine, the places and levels first, then the
qualifiers and the nodes things are placed by, then the target. A reading's :class:`Redo` is
where the answer is redone, the model writing on after it under the grammar.

Pure: the readings need the pattern, the lexicon and the question's words, never the engine
(no llama_cpp, numpy or ctypes), so the server's settings and metrics and the tests import them
alone. Why each earns its place, on held-out questions: docs/pattern-readings.md.

Add a reading in two places: its function (in the module of what it reads) and its line below.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import partial

from ecqa.readings.answer import Redo
from ecqa.readings.places import level_redo, place_redo, plural_name
from ecqa.readings.qualifiers import anchor_node, asked_value
from ecqa.readings.question import Question
from ecqa.readings.targets import asked_attribute, query_level, value_tested

Check = Callable[[str], "Redo | None"]


@dataclass(frozen=True)
class Reading:
    """One reading: its name (in settings, ``ecqa eval --readings`` and the metrics), the rules of
    PATTERNS.md it applies, ``bind(question, lexicon) -> (answer text -> Redo | None)``, and its
    examples and non-examples."""

    name: str
    rules: str
    bind: Callable[[Question, object], Check]
    # (question, answer, the answer as redone up to and with the fix; None: left as written),
    # each run by tests/readings/test_readings.py
    examples: tuple[tuple[str, str, str | None], ...] = ()


READINGS: tuple[Reading, ...] = (
    Reading("place", "3, 4, 7", lambda q, lx: partial(place_redo, places=q.named), (
        ("are the kids awake upstairs", "V4 kid > A state", "V1 upstairs"),
        ("are the kids awake upstairs", "V1 upstairs > V4 kid > A state", None),
        ("is the hoover in the kitchen or the hall", "V4 hoover > V2 ?", None))),  # offered: no node
    Reading("plural", "4", lambda q, lx: partial(plural_name, singular_of=lx.singular_of), (
        ("where are the coat hangers", "V4 coat hangers > V3 ?", "V4 coat hanger >"),
        ("where are my glasses", "V4 glasses > V3 ?", None))),  # only in the plural
    Reading("level", "7", lambda q, lx: partial(level_redo, level_of=lx.level_of), (
        ("where is the speaker", "V3 speaker > V2 ?", "V4"),
        ("where is the sofa", "V3 sofa > V2 ?", None))),
    Reading("anchor", "2, 3", lambda q, lx: partial(
        anchor_node, question=q.text, relation_words=lx.relation_words, singular_of=lx.singular_of,
        level_of=lx.level_of, is_being=lx.is_being, states=lx.attribute_values("state"), values=lx.tested_values), (
        ("how many controllers next to the xbox", "V4 controller > A count", "V4 xbox > V4 controller > A count"),
        ("is the cup on the table clean", "V3 table > V4 cup > A state", None),
        ("is the girl in the red dress asleep", "V4 girl > A state", None))),  # she wears it
    Reading("attribute", "6", lambda q, lx: partial(asked_attribute, question=q.text, asked=q.attribute), (
        ("what colour is the sofa", "V3 sofa > A material", "V3 sofa > A colour"),
        ("how mnay beds upstairs", "V1 upstairs > V3 bed > A color", "V1 upstairs > V3 bed > A count"),
        ("what colour is the sofa", "V3 sofa > A color", None))),  # either spelling
    Reading("value", "5, 6", lambda q, lx: partial(asked_value, question=q.text, values_of=lx.attribute_values), (
        ("did i leave the garage door open", "V2 garage > V3 door (open) > A state", "V2 garage > V3 door >"),
        ("is the open window locked", "V3 window (open) > A state", None))),  # tests "locked"
    Reading("tested", "6", lambda q, lx: partial(value_tested, question=q.text, attribute_of_value=lx.attribute_of_value,
                                                 attributes=lx.attribute_spellings), (
        ("hob on?", "V3 hob > A existence", "V3 hob > A state"),
        ("is the mug red", "V4 mug > A colour", None),
        ("is the hallway clear", "V3 hallway > A existence", None))),  # another sense
    Reading("query level", "6", lambda q, lx: query_level, (
        ("what is next to the tv", "V3 tv > V4 ? (next to)", "V3 tv > V3 ? (next to)"),
        ("what is in the box", "V3 box > V3 ? (in)", "V3 box > V4 ? (in)"),
        ("what is on the bed", "V3 bed > V4 ? (on)", None))),
)
NAMES: tuple[str, ...] = tuple(r.name for r in READINGS)


def select(spec: str | Sequence[str]) -> tuple[str, ...]:
    """The readings ``spec`` names, in the order they run (the registry's, whatever the order
    given): "all", "none", names (a list, or one string of them separated by commas: ``"place,level"``),
    or all but some, each after a "-" (``"-tested,-where"``: what the ablation of
    docs/pattern-readings.md runs). An unknown name is an error that lists the known ones. Its
    own result selects the same (an empty tuple: none)."""
    if not isinstance(spec, str) and len(spec) == 0:
        return ()
    if isinstance(spec, str):
        if spec.strip() in ("all", "none"):
            return NAMES if spec.strip() == "all" else ()
        spec = spec.split(",")
    given = [s.strip() for s in spec if s.strip()]
    if not given:
        raise ValueError("readings: empty; 'all', 'none', or names")
    dropped = [s[1:].strip() for s in given if s.startswith("-")]
    if dropped and len(dropped) != len(given):
        raise ValueError(f"readings: {','.join(given)!r} both names readings and drops some; do one or the other")
    if unknown := sorted(set(dropped or given) - set(NAMES)):
        raise ValueError(f"readings: unknown {', '.join(map(repr, unknown))}; "
                         f"'all', 'none', names, or names to drop after '-', of: {', '.join(NAMES)}")
    return tuple(n for n in NAMES if (n not in dropped if dropped else n in given))


def label(names: Sequence[str]) -> str:
    """``names`` (:func:`select`'s) as one short word for a report's name: "all", "none", the
    names joined by "+", or "no-" and those dropped from all (a name, not a spec for :func:`select`)."""
    if tuple(names) == NAMES or not names:
        return "all" if names else "none"
    dropped = [n for n in NAMES if n not in names]
    joined = "+".join(n.replace(" ", "-") for n in (names if len(names) <= len(dropped) else dropped))
    return joined if len(names) <= len(dropped) else f"no-{joined}"


def bind(question: str, lexicon, names: Sequence[str] = NAMES) -> dict[str, Check]:
    """The readings ``names`` (:func:`select`) of one question, by name, in the order they run:
    each ``answer text -> Redo | None``, for ``ecqa.decoding.loop.relevel``."""
    q = Question.read(question, lexicon)
    return {r.name: r.bind(q, lexicon) for r in READINGS if r.name in names}


__all__ = ["NAMES", "READINGS", "Reading", "Redo", "bind", "label", "select"]
