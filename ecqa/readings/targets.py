"""Readings of the target (PATTERNS.md rule 6): the attribute a question asks by name, the attribute
a yes/no question tests by its value, a query's level."""

from __future__ import annotations

import re

from ecqa.pattern import Attribute, Query
from ecqa.readings.answer import Redo, read_answer, redo_step
from ecqa.readings.question import ASKS_BY_NAME, NO_QUALIFIER, WHERE_WORDS, asked_text, phrases_said
from ecqa.words import one_edit


def asked_attribute(text: str, question: str, asked: tuple[str, frozenset[str]] | None) -> Redo | None:
    """The attribute a question asks for by name (``asked``, :func:`attribute_asked`: "um so what
    color did we end up painting the accent wall" -> ``V3 accent wall > V3 ? (next to)``): rule 6
    makes the target the attribute the question asks for. A target that is not that attribute in
    either spelling is redone as it, singular and as said (rule 4: "colours" -> ``A colour``).
    A location query stays where the question also asks where ("what colour is it and where did
    I put it"). Checked against the gold of every set we have: 1,870 questions ask an attribute
    so, and every target is that attribute. None when there is nothing to fix."""
    if asked is None or (parsed := read_answer(text)) is None:
        return None
    (pattern, starts), (said, spellings) = parsed, asked
    if isinstance(pattern.target, Attribute) and pattern.target.name in spellings:
        return None
    # a where the question asks too ("what colour is it and where did i put it") keeps its query
    where = isinstance(pattern.target, Query) and pattern.target.relation is None
    if where and WHERE_WORDS.search(re.sub(r"\bwhich\b", "", question)):
        return None
    return redo_step(text, starts[-1], f"A {said}")


# a question whose last word is a value it does not test: whether something is there ("is
# there a light on"), how many, what a sign says ("does the sign say closed"), a name ("is the
# dog called honey"), what a thing has on ("does the cat have a collar on"), a setting ("is the
# heating turned up"), what is done to it ("being worn")
_NOT_A_TEST = re.compile(r"\b(?:there|theres|there's|anything|anyone|anybody|something|someone|somebody|count|"
                         r"number of|say|says|said|read|reads|written|name|named|called|have|has|had|got|wear|wears|"
                         r"wearing|being|turn|turned|set)\b")


# values that end a yes/no question in another sense: "is the hallway clear", "is the picture
# straight", "is the milk still fresh" (its freshness)
_OTHER_SENSE = frozenset({"clear", "natural", "straight", "fresh", "stale"})

_BEFORE_A_NOUN = NO_QUALIFIER | {"last", "first", "other"}  # "did the kids eat the last orange"


def value_tested(text: str, question: str, attribute_of_value, attributes) -> Redo | None:
    """The attribute a yes/no question tests by ending with one of its values ("hob on?", "kettle
    on?", "is the duvet stripy", "are any of the windows open"): rule 6 makes the target the
    attribute tested (``V3 hob > A state``, not ``A existence`` nor a where; "Is the mug red?" ->
    ``A color``). ``attribute_of_value(value)``: that attribute, or None (``Lexicon.attribute_of_value``).
    Only where the question (up to its first "?") asks by a value, not by name (none of
    ``ASKS_BY_NAME``, a misspelt "where", nor an attribute's name: "the brand of the stove
    that's on"), nor where (``WHERE_WORDS``), nor in another sense (``_NOT_A_TEST``: whether
    something is there, what a sign says, a setting...), and ends with the value, not said as a
    noun ("in the flat"), not the end of a name the answer holds ("the wine glass"), not a word
    of ``_OTHER_SENSE`` ("is the hallway clear"). Checked against the gold of every set we have:
    811 questions end so, every one labelled with that attribute. A target in either spelling
    stands ("colour"); any other is redone as the attribute, the model writing on. None when
    there is nothing to fix."""
    if (parsed := read_answer(text)) is None:
        return None
    (pattern, starts), asked = parsed, asked_text(question).strip(" .!,")
    words = asked.split()
    if (ASKS_BY_NAME.search(asked) or _NOT_A_TEST.search(asked) or WHERE_WORDS.search(question) or phrases_said(asked, attributes)
            or any(one_edit(w, where) for w in words if len(w) >= 4 for where in ("where", "wheres", "which"))):  # "wheer"
        return None
    # a value said as a noun is none tested ("in the flat", "the last orange"), nor one that ends
    # a name ("is the spoon in the wine glass", "are we out of toilet paper")
    value, tested = next(((v, a) for n in (3, 2, 1) if len(words) > n and words[-n - 1] not in _BEFORE_A_NOUN
                          and (v := " ".join(words[-n:])) not in _OTHER_SENSE and (a := attribute_of_value(v))),
                         (None, None))
    target = pattern.target
    if (tested is None or isinstance(target, Attribute) and target.name in attributes.get(tested, ())
            or any(f" {step.name}".endswith(f" {value}") for step in pattern.steps)):
        return None
    return redo_step(text, starts[-1], f"A {tested}")


def query_level(text: str) -> Redo | None:
    """A query with a relation at another level than rule 6 gives it: what is on or in a node is
    ``V4 ? (on)``, ``V4 ? (in)``; what is next to, near, under, behind... a V3 node is at V3, around
    a V4 node at V4 (``V3 tv > V4 ? (next to)`` becomes ``V3 tv > V3 ? (next to)``). Redone from the
    query's level digit, the query written whole. None when it is at its level, for a query
    beside a room or a storey (the rule says nothing of those), or for no valid pattern."""
    if (parsed := read_answer(text)) is None:
        return None
    pattern, starts = parsed
    query, anchor = pattern.target, pattern.steps[-1].level
    if not isinstance(query, Query) or query.relation is None or anchor < 3:
        return None
    level = 4 if query.relation in ("on", "in") else anchor
    if query.level == level:
        return None
    return Redo(starts[-1] + 1, f"{level} ? ({query.relation})")  # "V" then the digit
