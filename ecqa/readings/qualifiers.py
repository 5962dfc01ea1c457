"""Readings of the nodes and qualifiers a question singles things out by (PATTERNS.md rules 2, 5
and 6): the thing another is placed by, the value a yes/no question tests written as a qualifier."""

from __future__ import annotations

import re

from ecqa.pattern import SEPARATOR, Attribute, Node, Query, validate_steps
from ecqa.readings.answer import Redo, read_answer, redo_step, requalified
from ecqa.readings.question import (
    ASKS_BY_NAME,
    DETERMINERS,
    FUNCTION_WORDS,
    NO_QUALIFIER,
    asked_text,
    ends_with,
    phrases_said,
)
from ecqa.words import WORD

_ENDS_A_NAME = NO_QUALIFIER - {"of"}  # "the chest of drawers" is one name


# where a person is seen rather than placed ("is the baby on the monitor asleep", "is dad on the computer")
_SEEN_ON = frozenset({"tv", "television", "computer", "screen", "monitor", "mirror", "camera", "photo", "picture",
                      "laptop", "tablet", "phone"})


def anchor_node(text: str, question: str, relation_words, singular_of, level_of, is_being,
                states: frozenset[str], values: frozenset[str]) -> Redo | None:
    """A thing the question places another by ("the controllers next to the xbox", "the thermos
    in the lunch bag", "my husband asleep in his armchair") is a node, before the thing it
    places (rule 2: coarse to fine, the robot goes to the anchor first). Where the answer holds
    the placed thing (said just before the relation, or before a pose: ``states``) but not the
    anchor, the anchor is put in before it: a thing the lexicon knows at V3 or V4 (``level_of``;
    said in the plural too, ``singular_of``), at its level, with the words said before its name
    as qualifiers (``values``: the lexicon's, so that "light gray" is one), the rest of the
    answer after it (``V4 xbox > V4 controller > A count``). ``relation_words``: what people
    say for each relation (``Lexicon.relation_words``), and "at". Within one clause of the
    question ("the television. sorry, i'm in the car" places nothing) and only with a
    determiner after the relation ("on fire", "at night", "the book on plants" place nothing).
    Not an anchor: a person or a pet (``is_being``), a storey, a room, a value ("on the radiator
    orange?"), one of alternatives ("on the table or the shelf"), a small thing a person or a
    pet is in, on or at (they wear it or use it: "the girl in the red dress", "is mum on the
    phone"), a screen or a mirror a person is seen on (``_SEEN_ON``), "the light" one is in, the
    state a yes/no question tests ("is the kettle on the cups are out"), or a thing whose words
    the answer holds already ("the man in a black shirt", ``V3 nightstand``). Nor where the
    target is a where of a question that says "or", nor where the pattern would break rule 2.
    Checked against the gold of every set we have: no gold pattern leaves such an anchor out.
    None when there is nothing to fix."""
    if (parsed := read_answer(text)) is None:
        return None
    (pattern, starts), steps = parsed, list(parsed[0].steps)
    # places offered as alternatives for where a thing is are what it asks ("on the table, or in the drawer?")
    if isinstance(pattern.target, Query) and pattern.target.relation is None and re.search(r"\bor\b", question):
        return None
    held = {w for step in steps for phrase in (step.name, *step.qualifiers) for w in phrase.split()}
    relations = sorted((*relation_words, "at"), key=lambda r: -len(r.split()))  # "in front of" before "in"
    for clause in re.split(r"[.,;:!]", asked_text(question)):
        if (redo := _anchor_in(clause, text, pattern, starts, steps, held, relations, singular_of, level_of,
                               is_being, states, values)) is not None:
            return redo
    return None


def _anchor_in(clause, text, pattern, starts, steps, held, relations, singular_of, level_of, is_being, states,
               values):
    """:func:`anchor_node` on one clause of the question."""
    words = WORD.findall(clause)
    firsts = {r.split()[0] for r in relations}

    def anchor_at(j: int) -> Node | None:
        """The thing named by the phrase from words[j] to the next function word or relation:
        its longest span the lexicon knows, the leftmost of those, outside the values it says
        ("the light brown base cabinet in the hall" -> "base cabinet", "the towel on the
        radiator orange?" -> "radiator"), singular, at its level, the words said before it its
        qualifiers (``V3 base cabinet (light brown)``, ``V3 shelf (bottom, blue)``); None if
        that is no V3 or V4 thing ("the tv room"), nor where it is one of alternatives the
        question asks between."""
        end = next((k for k in range(j, min(j + 6, len(words))) if words[k] in _ENDS_A_NAME or words[k] in firsts),
                   min(j + 6, len(words)))
        valued = [(k, m) for k in range(j, end) for m in range(k + 1, end + 1) if " ".join(words[k:m]) in values]

        def in_a_value(a: int, b: int) -> bool:  # "orange", or the "light" of "light blue"; not "double bed"
            return any((a, b) == (k, m) or (m - k > 1 and a < m and k < b and not (a <= k and m <= b)) for k, m in valued)

        known = [(m - k, -k, name, m) for k in range(j, end) for m in range(k + 1, end + 1) if not in_a_value(k, m)
                 and level_of(name := singular_of(" ".join(words[k:m])) or " ".join(words[k:m])) is not None]
        if not known:
            return None
        _, minus_start, name, stop = max(known)  # the longest, then the leftmost
        start = -minus_start
        if words[stop:stop + 1] == ["or"]:  # alternatives it asks between ("on the table or the shelf")
            return None
        if name == "floor" and start > j and words[start - 1] in FUNCTION_WORDS.storey:  # a storey (rule 7)
            return None
        if level_of(name) not in (3, 4) or is_being(name):
            return None
        quals, k = [], j  # the words before the name, each value of several words one qualifier ("light gray")
        while k < start:
            m = max((m for m in range(k + 1, start + 1) if " ".join(words[k:m]) in values), default=k + 1)
            quals.append(" ".join(words[k:m]))
            k = m
        return Node(level_of(name), name, tuple(quals))

    for i in range(1, len(words)):
        relation = next((r for r in relations if words[i:i + len(r.split())] == r.split()), None)
        if relation is None:
            continue
        j = i + len(relation.split())
        # a thing placed is said with its determiner ("in the lunch bag", "in his armchair"), not
        # a state, a time or a topic ("on fire", "at night", "the book on plants")
        if words[j:j + 1] == [] or words[j] not in DETERMINERS:
            continue
        if (node := anchor_at(j + 1)) is None or not held.isdisjoint(node.name.split()) \
                or node.name.replace(" ", "") in {step.name.replace(" ", "") for step in steps}:  # "night stand"
            continue
        # the thing placed: a node of the answer named just before the relation, a pose between
        placed = next((k for back in (0, 1, 2) if set(words[i - back:i]) <= states for n in (3, 2, 1)
                       for k, step in enumerate(steps) if i - back - n >= 0
                       and step.name in {said := " ".join(words[i - back - n:i - back]), singular_of(said)}), None)
        if placed is None:
            continue
        # a person or a pet "in" or "on" a small thing wears it or uses it ("the girl in the red
        # dress", "is mum on the phone", "the dog on its lead"), and one on a screen is seen there
        if is_being(steps[placed].name) and (node.level == 4 and relation in ("in", "on", "at") or node.name in _SEEN_ON):
            continue
        # "is the kettle on the cups are out": the state it tests, then another sentence
        target = pattern.target
        if isinstance(target, Attribute) and target.name == "state" and relation in states and placed == len(steps) - 1:
            continue
        if node.name == "light" and relation == "in":  # "is the plant in the light"
            continue
        redone = (node, *steps[placed:])
        if validate_steps((*steps[:placed], *redone), pattern.target) is not None:
            return None
        return redo_step(text, starts[placed], SEPARATOR.join([*(s.to_text() for s in redone), pattern.target.to_text()]))
    return None


def asked_value(text: str, question: str, values_of) -> Redo | None:
    """The value a yes/no question tests, written as a qualifier of the node it asks about
    ("did i leave the garage door open" -> ``V2 garage > V3 door (open) > A state``): rule 5
    makes qualifiers the words that single a node out, and rule 6 makes the tested value the
    attribute asked for (``V3 door > A state``), so it is no qualifier. Redone from that node's
    qualifiers without it, then " >". Only where the question (up to its first "?") asks by a
    value, not by name (none of ``ASKS_BY_NAME``: what, which, how, tell, know..., nor the
    attribute's own word: "what is the activity of the girl sleeping" keeps ``(sleeping)``), says
    exactly one value of the attribute (``values_of(attribute)``, the lexicon's), and ends with
    it: "is the open window locked" tests "locked" and keeps ``(open)``, "is the made bed tidy"
    keeps ``(made)``. None when there is nothing to fix."""
    if (parsed := read_answer(text)) is None:
        return None
    (pattern, starts), asked = parsed, asked_text(question)
    target = pattern.target
    if isinstance(target, Query) or ASKS_BY_NAME.search(asked) or phrases_said(asked, [target.name]):
        return None
    said = phrases_said(asked, values_of(target.name))
    node = pattern.steps[-1]
    # the value a yes/no question tests ends it ("is the door open"); one before the end is a
    # qualifier of a value the lexicon does not know ("is the made bed tidy")
    if len(said) != 1 or said[0] not in node.qualifiers or not ends_with(asked, said[0]):
        return None
    return requalified(starts[len(pattern.steps) - 1], node, [q for q in node.qualifiers if q != said[0]])
