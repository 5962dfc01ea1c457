"""Answers in the dataset's format, and the normalisation the benchmark compares with.

The dataset (``ecqa/datagen/families.py``) writes: a count as digits (``3``), yes/no as
``yes``/``no``, a location as the canonical name of the node (``kitchen``, ``sofa``, ``ground
floor``; ``floor`` for a thing standing on a room's floor), what is on X as the sorted distinct
canonical names joined by ``", "`` (``cup, plate``) or ``nothing``, an attribute as its value.
"""

from __future__ import annotations

import re
from collections.abc import Iterable

from ecqa.lexicon.function_words import load_function_words

NOTHING = "nothing"
_NUMBERS = {w: str(i) for i, w in enumerate(
    "zero one two three four five six seven eight nine ten eleven twelve thirteen fourteen fifteen sixteen "
    "seventeen eighteen nineteen twenty".split())}
_ARTICLES = frozenset(load_function_words().articles)
_YES = {"yes", "yeah", "yep", "true", "correct"}
_NO = {"no", "nope", "false"}


def format_count(n: int) -> str:
    return str(n)


def format_yesno(value: bool) -> str:
    return "yes" if value else "no"


def format_names(names: Iterable[str]) -> str:
    """What is on X: sorted distinct names, ``", "``-joined; ``nothing`` for none (as ``Writer.names``)."""
    out = sorted(set(names))
    return ", ".join(out) if out else NOTHING


def not_found(name: str, searched: Iterable[str]) -> str:
    where = ", ".join(searched)
    return f"I could not find the {name}" + (f" (searched: {where})" if where else " (there was nowhere to search)")


def none_in(name: str, place: str) -> str:
    """The map holds no such node in the place the question names (PATTERNS.md rule 3)."""
    return f"there is no {name} in the {place}"


def normalise_answer(text: str) -> str:
    """Lowercase, no punctuation or articles, number words as digits, yes/no words as yes/no,
    and a list as its sorted items (", " / " and " separated), so that "The plate and a cup." and
    "cup, plate" compare equal."""
    text = text.strip().lower()
    text = re.sub(r"[^a-z0-9,' -]+", " ", text)
    items = [i for i in re.split(r",|\band\b", text) if i.strip()]
    out = []
    for item in items:
        words = [_NUMBERS.get(w, w) for w in item.split() if w not in _ARTICLES]
        if len(words) == 1 and words[0] in _YES:
            words = ["yes"]
        elif len(words) == 1 and words[0] in _NO:
            words = ["no"]
        if words:
            out.append(" ".join(words))
    return ", ".join(sorted(set(out))) if len(out) > 1 else (out[0] if out else "")


def answers_match(predicted: str, gold: str) -> bool:
    return normalise_answer(predicted) == normalise_answer(gold)
