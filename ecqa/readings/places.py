"""Readings of the places and levels a pattern names (PATTERNS.md rules 3, 4 and 7): a storey or
room the question names and the answer leaves out, a name at another level than the lexicon's, a
name in the plural."""

from __future__ import annotations

from ecqa.pattern import Node, Query, rule_violation
from ecqa.readings.answer import Redo, read_answer


def misplaced_level(text: str, level_of) -> tuple[int, int] | None:
    """The first node of the pattern ``text`` whose name ``level_of`` knows at another level:
    (the index in ``text`` of the node's level digit, the level its name has). None when every
    known name sits at its level, when ``text`` is no valid pattern, or when that level would
    break rule 2 after the nodes before it (a pattern must stay valid)."""
    if (parsed := read_answer(text)) is None:
        return None
    (pattern, starts), prev = parsed, None
    for step, start in zip(pattern.steps, starts):
        level = level_of(step.name)
        if level is not None and level != step.level:
            if rule_violation(prev, Node(level, step.name)) is not None:
                return None
            return start + 1, level  # "V" then the digit
        prev = step.level
    return None


def unnamed_place(text: str, places: dict[str, int]) -> tuple[int, int, str] | None:
    """The first storey or room of ``places`` (:func:`question_places`) that the pattern
    ``text`` leaves out: (the index in ``text`` of the level digit where its node goes, its
    level, 1 or 2, and its name: the first of that level the question names).

    A place counts as named when the pattern has a step at its level (a node, or the query
    ``V1 ?`` of "upstairs or downstairs?"), and a place is named when a name or qualifier holds
    its word (``V3 door (garden)``, ``V4 gym bag``; "the garden hose in the garage" still lacks
    the garage). Its node goes where rule 2 puts its level: before the first node (or query) at
    a finer level. A V1 node whose name holds a storey the question names among other words
    (``V1 open upstairs``) is that storey misnamed: it goes in that node's place. None when every
    place is named, when ``text`` is no valid pattern, or when nothing finer follows (an
    attribute right after the coarser nodes)."""
    if not places or (parsed := read_answer(text)) is None:
        return None
    pattern, starts = parsed
    steps = [*pattern.steps, *([pattern.target] if isinstance(pattern.target, Query) else [])]
    # each name and qualifier apart, so that two side by side cannot spell a two-word place
    named_words = "|".join(f" {w} " for s in pattern.steps for w in (s.name, *s.qualifiers))
    # a storey said inside a longer V1 name ("V1 open upstairs" for "are any of the windows open
    # upstairs"): a V1 node is a storey (rule 7), so that node is the storey, misnamed
    first = pattern.steps[0]
    if first.level == 1 and first.name not in places:
        inside = [p for p, lv in places.items() if lv == 1 and f" {p} " in f" {first.name} "]
        if inside:
            return starts[0] + 1, 1, inside[0]
    for level in (1, 2):
        if any(s.level == level for s in steps):
            continue
        wanted = [p for p, lv in places.items() if lv == level and f" {p} " not in named_words]
        if not wanted:
            continue
        for step, start in zip(steps, starts):
            if step.level > level:
                return start + 1, level, wanted[0]  # "V" then the digit
    return None


def place_redo(text: str, places: dict[str, int]) -> Redo | None:
    """:func:`unnamed_place` as a :class:`Redo`: the level digit and the place's name (given only
    "V1", the model wrote "V1 bedroom" for "the bedroom upstairs"), or the digit alone."""
    if (place := unnamed_place(text, places)) is None:
        return None
    pos, level, name = place
    return Redo(pos, f"{level} {name}", str(level))


def level_redo(text: str, level_of) -> Redo | None:
    """:func:`misplaced_level` as a :class:`Redo`: the level digit the lexicon gives the name."""
    if (fix := misplaced_level(text, level_of)) is None:
        return None
    return Redo(fix[0], str(fix[1]))


def plural_name(text: str, singular_of) -> Redo | None:
    """A node named in the plural ("where are the coat hangers" -> ``V4 coat hangers > V3 ?``):
    rule 4 makes names singular, so the first such name is redone as its singular
    (``singular_of(name)``, the lexicon's: None for a singular, a noun that exists only in the
    plural, or a name made with "of"), with what followed it (" >" or " ("), so that the model
    cannot write the plural's ending again, then goes on. Checked against the gold of every set
    we have: no name it makes singular. None when there is nothing to fix."""
    if (parsed := read_answer(text)) is None:
        return None
    pattern, starts = parsed
    for step, start in zip(pattern.steps, starts):
        if (one := singular_of(step.name)) is not None:
            pos = start + len(f"V{step.level}")
            end = pos + 1 + len(step.name)
            return Redo(pos, f" {one}{text[end:end + 2]}")  # the space joins the word after it (" coat")
    return None


