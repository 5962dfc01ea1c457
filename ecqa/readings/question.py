"""The question as the readings see it: what it asks (its words up to the first "?"; what follows
one is an afterthought), the storeys and rooms it names and offers, the attribute it asks by name,
its "with" phrases, and the function words the readings test it by. :class:`Question` is the
question analysed once, for every reading of one answer."""

from __future__ import annotations

import re
from dataclasses import dataclass

from ecqa.lexicon.function_words import load_function_words
from ecqa.words import one_edit


def asked_text(question: str) -> str:
    """What ``question`` asks: its text up to its first "?". What follows one is an afterthought
    ("are the children in the basement? I told them it isn't a playroom"), which names no node of
    the pattern and asks nothing."""
    return question.split("?", 1)[0]


# Where-words (PATTERNS.md rule 6: a query without a relation asks where): a question that says
# none of them, and opens as a yes/no question or asks how many, asks for an attribute. "or"
# offers places ("is the hoover in the kitchen or the hall"); "seen", "spotted", "find", "leave",
# "put" make an indirect where. Checked against the gold of every set we have: no location target
# lacks them. Wide on purpose ("room" in "living room", "left" as a side): a where-word only
# keeps an answer as the model wrote it.
WHERE_WORDS = re.compile(r"\b(?:where|wheres|where's|whered|which|room|floor|storey|level|see|saw|seen|spot|spotted|"
                         r"notice|noticed|find|found|lost|located|go|gone|went|or|put|leave|left|keep|kept|anywhere|"
                         r"somewhere)\b")


# the words of a question that asks for an attribute by name, not by testing one of its values
ASKS_BY_NAME = re.compile(r"\b(?:what|what's|whats|which|where|where's|who|who's|whose|how|tell|describe|know)\b")


FUNCTION_WORDS = load_function_words()
# Words that single nothing out (rules 4 and 5 drop articles, prepositions, determiners and
# quantifiers): a qualifier of only these ("V3 bed (may)" for "how mnay beds", "V4 man (in)") is
# none. Not "can", "on", "off", "up": things and states ("the shelf with the can", "the lamp that's on").
NO_QUALIFIER = FUNCTION_WORDS.singling_out_nothing
DETERMINERS = FUNCTION_WORDS.determiners


def question_places(question: str, places_in) -> dict[str, int]:
    """The storeys and rooms a question names (``places_in(text)``: singular -> level, the
    lexicon's :meth:`~ecqa.lexicon.Lexicon.places_in`), up to its first question mark: what
    follows one is an afterthought ("are the children in the basement? I told them it isn't a
    playroom"), which names no node of the pattern."""
    return places_in(asked_text(question))


# Attributes a "what ..." question does not ask by that name: where something is is a query
# (rule 6: "what location is the fridge in" asks ``V2 ?``), and "what number of people" a count
_NOT_ASKED_BY_NAME = frozenset({"location", "position", "existence", "count", "number of people"})


# what follows "what colour" when it asks for the colour: a verb ("what colour is the sofa", "what
# colour did we paint the wall") or nothing, not a noun ("what label maker is on the desk") nor
# the rest of an aside ("i forgot what colour it is")
_ASKING_VERB = "(?:" + "|".join(sorted((*FUNCTION_WORDS.verbs, "'s", "s"), key=len, reverse=True)) + ")"


def attribute_asked(question: str, attributes: dict[str, frozenset[str]],
                    is_being=None) -> tuple[str, frozenset[str]] | None:
    """The attribute a question (up to its first "?") asks for by its words, as the pattern
    writes it, and the targets that answer it (``attributes``: each attribute's name -> its
    spellings, ``Lexicon.attribute_spellings``); None if it asks none so:
    - a name after "what" or "which" and before a verb or the end ("what colours are the
      chairs", "which brand is the kettle"), as said and singular;
    - "what time is it" or "what time does ... say" (show, read...): ``time shown``, not "what
      time did the kids go to bed";
    - "how many", or a misspelling of "many" after "how" ("how mnay beds": the speller leaves a
      word two real words are one edit from as typed; not "how mary is doing"), with no unit
      after it ("how many degrees is the oven set to"): ``count`` (rule 6);
    - "what does ... say" in one clause, naming no attribute ("what does the note on the fridge
      say"; not "what does the label of the jar say", "what do they do, the nanny says...", nor
      what someone said, "what did grandma say"): ``writing``, the generator's reading, or what a
      display shows (``time shown``, ``screen content``...: "what does the clock say");
    - "what is ... doing" that opens the question, of a person or a pet ("what are the kids doing
      upstairs", "what is the girl on the sofa doing"; ``is_being``, the lexicon's, or he, she,
      they): ``activity``; not "what is the
      washing machine doing", nor "what are my keys doing in the fridge"."""
    asked = asked_text(question)
    names = sorted((a for a in attributes if a not in _NOT_ASKED_BY_NAME), key=len, reverse=True)
    match = re.search(r"\b(?:what|which) (" + "|".join(map(re.escape, names)) + rf")s?(?:'s|\s+{_ASKING_VERB}\b|\s*$)",
                      asked)
    if match is not None:
        return match[1], attributes[match[1]]
    if re.search(rf"\bwhat time (?:is it\b|{_ASKING_VERB}\b[^,;.!]*\b(?:says?|shows?|shown|reads?|displays?)\b)", asked):
        return "time shown", attributes.get("time shown", frozenset({"time shown"}))
    how = re.search(rf"\bhow ([a-z]+) (?!{_ASKING_VERB}\b|{_UNITS}\b)", asked + " ")
    if how and (how[1] == "many" or len(how[1]) >= 4 and one_edit(how[1], "many")):
        return "count", attributes.get("count", frozenset({"count"}))
    if re.search(r"\bwhat (?:does|do)\b[^,;.!]*\bsay\b", asked) and not phrases_said(asked, attributes):
        return "writing", frozenset({"writing", *(a for a in _SHOWN if a in attributes)})
    doing = re.search(r"\bwhat(?:'s|s| is| are| was| were) ([^,;.!]*?) ?\bdoing\b(?! in\b| on\b)", asked)
    if doing and asked.find("what") == doing.start() and (subject := doing[1].split()) and is_being is not None and (
            subject[-1] in ("he", "she", "they")
            or any(is_being(" ".join(subject[k:k + n])) for n in (1, 2) for k in range(len(subject)))):
        return "activity", attributes.get("activity", frozenset({"activity"}))
    return None


# what "how many" counts that is no thing ("how many degrees is the oven set to": a setting)
_UNITS = r"(?:degrees|minutes|hours|seconds|days|weeks|months|years|times|percent|miles|metres|meters|inches|feet)"


# what a thing may say besides its writing: a display's reading ("what does the clock say")
_SHOWN = ("text", "time shown", "number shown", "month shown", "screen content", "temperature")


def offered_places(question: str, places: dict[str, int]) -> tuple[str, str, int] | None:
    """Two storeys or two rooms of ``places`` (:func:`question_places`) that the question offers
    as alternatives ("is the hoover in the kitchen or the hall", "upstairs or downstairs"): the
    first pair and their level, or None."""
    asked = asked_text(question)
    for a, level in places.items():
        for b, other in places.items():
            if a != b and level == other and re.search(
                    rf"(?<![\w'-]){re.escape(a)}(?:'s)?,? or (?:in |on |at )?(?:the )?{re.escape(b)}(?![\w'-])", asked):
                return a, b, level
    return None


def ends_with(text: str, phrase: str) -> bool:
    """``text`` (a question up to its "?") ends with the words of ``phrase``."""
    return re.search(rf"(?<![\w'-]){re.escape(phrase)}[\s.!,]*$", text) is not None


def phrases_said(text: str, phrases) -> list[str]:
    """The phrases ``text`` says as whole words, each time it says one (the longest where they overlap)."""
    if not phrases:
        return []
    names = sorted(phrases, key=len, reverse=True)
    return re.findall(r"(?<![\w'-])(" + "|".join(map(re.escape, names)) + r")(?![\w'-])", text)


@dataclass(frozen=True)
class Question:
    """A question analysed once for every reading of one answer: its text, the storeys and rooms
    it names (singular -> level), the two it offers as alternatives (and their level), the places
    it names that are not offered (the nodes a pattern of it holds), and the attribute it asks by
    name with the targets that answer it (:func:`attribute_asked`)."""

    text: str
    places: dict[str, int]
    offered: tuple[str, str, int] | None
    attribute: tuple[str, frozenset[str]] | None

    @classmethod
    def read(cls, text: str, lexicon) -> Question:
        places = question_places(text, lexicon.places_in)
        return cls(text, places, offered_places(text, places),
                   attribute_asked(text, lexicon.attribute_spellings, lexicon.is_being))

    @property
    def named(self) -> dict[str, int]:
        """The places it names as nodes: offered places are alternatives, never a node to put in."""
        offered = self.offered[:2] if self.offered is not None else ()
        return {p: lv for p, lv in self.places.items() if p not in offered}
