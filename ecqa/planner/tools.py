"""The planner's tools besides Observation (Lan et al., TCSVT 2025, section III):

- Language Parsing: the parser's ``parse`` (``parsers.py``).
- LLM-based Plan: the parser's ``perceive`` (remote or close look), and the simplified question
  for the final look, built from the pattern (:func:`simplified_question`: "What is the title
  of the book?"). Our final look is answered by reading the view (:func:`said_values` tells
  the yes/no questions that test one value, from the pattern and the lexicon).
- Rule-based Plan: where to observe, from the pattern (:func:`observation_rule`), as PATTERNS.md
  says: an ``attr`` target of class remote is observed from the parent of the last node, close
  at the node; a query with a relation at the node; a location target is a search for the node,
  coarse to fine.
"""

from __future__ import annotations

import functools
import re
from dataclasses import dataclass

from ecqa.lexicon import load_lexicon
from ecqa.lexicon.function_words import load_function_words
from ecqa.pattern import Attribute, Pattern, Query

COLLECTIVE = ("count", "existence")  # targets about every node of a kind, not about one node


@dataclass(frozen=True)
class ObservationRule:
    """Where the robot observes for a pattern's target.

    ``where`` is ``parent`` (stand at the parent of the last node), ``node`` (at the last node)
    or ``search`` (find the last node, coarse to fine). ``step`` is the index in
    ``pattern.steps`` of the node to stand at; None with ``parent`` means the room that holds
    the last node in the home (PATTERNS.md: "the node before n, or the room that holds n"),
    because the pattern names no room or finer node before it.
    """

    where: str
    step: int | None
    reason: str

    def describe(self, pattern: Pattern) -> str:
        if self.where == "search":
            return f"search for {pattern.last_node.name}, coarse to fine"
        if self.step is None:
            return f"observe from the room that holds the {pattern.last_node.name}"
        return f"observe at the {pattern.steps[self.step].name}"


def observation_rule(pattern: Pattern, perception: str | None = None) -> ObservationRule:
    """The rule-based plan of PATTERNS.md for this pattern (``perception`` overrides the class
    attached to the pattern, as the LLM-based Plan's answer does)."""
    n = len(pattern.steps) - 1
    target = pattern.target
    if isinstance(target, Query):
        if target.relation is not None:
            return ObservationRule("node", n, f"a query with a relation ({target.relation}) is observed at its anchor")
        return ObservationRule("search", n, f"a location target (V{target.level} ?): search the graph for the node")
    cls = perception or target.perception or "close"
    if cls == "close":
        return ObservationRule("node", n, f"{target.name} is close-range: observe at the node itself")
    before = n - 1
    if before >= 0 and pattern.steps[before].level >= 2:
        return ObservationRule("parent", before, f"{target.name} is remote: observe from the node before it")
    if before >= 0 and target.name in COLLECTIVE:
        return ObservationRule("parent", before, f"{target.name} is remote: observe from the floor's rooms")
    return ObservationRule("parent", None, f"{target.name} is remote: observe from the room that holds the node")


# ---------------------------------------------------------------------------------------------
# The LLM-based Plan's final question, and reading a yes/no question's tested value
# ---------------------------------------------------------------------------------------------
def _plural(name: str) -> str:
    lex = load_lexicon()
    hit = lex.kind_of(name)
    if hit:
        for noun in getattr(lex, hit[0])[hit[1]].nouns:
            if noun.singular == name:
                return noun.plural
    return name if name.endswith("s") else name + "s"


_REL_WORDS = {"left of": "to the left of", "right of": "to the right of"}
_LOCATION = {1: "Which floor is the {n} on?", 2: "Which room is the {n} in?", 3: "Where is the {n}?",
             4: "What is the {n} with?"}


def simplified_question(pattern: Pattern) -> str:
    """The question asked at the final look, about the last node only: "What is the title of the book?"."""
    name = pattern.last_node.name
    t = pattern.target
    if isinstance(t, Query):
        if t.relation is None:
            return _LOCATION[t.level].format(n=name)
        return f"What is {_REL_WORDS.get(t.relation, t.relation)} the {name}?"
    if t.name == "count":
        return f"How many {_plural(name)} are there?"
    if t.name == "existence":
        return f"Is there a {name}?"
    if t.name == "color":
        return f"What color is the {name}?"
    return f"What is the {t.name} of the {name}?"


@functools.cache
def attribute_values(attribute: str) -> tuple[str, ...]:
    """Every value the lexicon gives the attribute, longest first (for reading a question)."""
    lex = load_lexicon()
    values: set[str] = set()
    for section in (lex.parts, lex.big, lex.items, lex.beings):
        for kind in section.values():
            values.update(kind.attributes.get(attribute, ()))
    return tuple(sorted(values, key=lambda v: (-len(v), v)))


@functools.cache
def qualifier_attributes(value: str) -> frozenset[str]:
    """The attributes a qualifier may be a value of ("brass": color or material)."""
    lex = load_lexicon()
    out = set()
    for section in (lex.parts, lex.big, lex.items, lex.beings):
        for kind in section.values():
            out.update(a for a, vals in kind.attributes.items() if value in vals)
    if value in {p for b in lex.beings.values() for p in b.poses}:
        out.add("pose")
    return frozenset(out)


# A value that is also a preposition ("on", "off", "in") is one when a determiner follows it:
# "the book on the table", "the cup off the shelf"; so are "out", "up", "down" and "over"
# before "in the": "the fridge down in the garage"; and "on top of the fridge".
_DETERMINERS = load_function_words().determiners | {"top"}
_PREPOSITIONS = frozenset({"on", "off", "in", "out", "up", "down", "over", "under"})
_CONNECTORS = frozenset({"out", "up", "down", "over"})  # "the fridge out in the garage"; but "is the light on in the hall" tests on


def said_values(question: str, pattern: Pattern, attribute: str, observed: str | None = None) -> list[str]:
    """The values of ``attribute`` that the question says beyond what its pattern names: none
    when it asks for the value ("What color is the red mug?": red is a qualifier), one when it
    tests it ("Is the lamp on the white table red?" -> red; "kettle on?" -> on), two or more for an
    alternative ("Is it red or blue?"). Read from the pattern and the lexicon's values, never from
    phrasings; a value followed by a determiner is a preposition ("the cup on the table")."""
    def home_words(text: str) -> str:  # "grey" is the home's "gray"
        return " ".join(canonical_attribute(w) for w in re.sub(r"[^a-z0-9'-]+", " ", text.lower()).split())

    q = f" {home_words(question)} "
    for step in pattern.steps:  # what the pattern already says is not tested
        for phrase in sorted((step.name, *step.qualifiers), key=len, reverse=True):
            q = q.replace(f" {home_words(phrase)} ", " _ ")
    pool = list(attribute_values(attribute))
    if observed and observed not in pool:
        pool.append(observed)
    found: list[tuple[int, str]] = []
    for value in sorted(pool, key=len, reverse=True):  # longest first: "dark blue" before "blue"
        for m in re.finditer(re.escape(f" {value} "), q):
            rest = q[m.end():].split()
            if value in _PREPOSITIONS and rest and (rest[0] in _DETERMINERS or (
                    value in _CONNECTORS and rest[0] == "in" and len(rest) > 1 and rest[1] in _DETERMINERS)):
                continue
            found.append((m.start(), value))
            q = q[:m.start()] + " " + "_" * (m.end() - m.start() - 2) + " " + q[m.end():]
    return list(dict.fromkeys(v for _, v in sorted(found)))


@functools.cache
def canonical_attribute(name: str) -> str:
    """The home's word for one the question spells its own way ("colour" -> "color", "grey" -> "gray")."""
    return {brit: us for us, brit in load_lexicon().spellings.items()}.get(name, name)


def is_attribute(pattern: Pattern, *names: str) -> bool:
    return isinstance(pattern.target, Attribute) and (not names or pattern.target.name in names)
