"""The function words: the words that name no thing (articles, owners, auxiliaries...), by kind,
from ``function_words.yaml`` next to this file. One list of them, checked once at load, for every
reader of a question: the readings, the planner, the question's-words grammar and the generator.

Apart from the lexicon (:func:`ecqa.lexicon.load_lexicon`) because it is small and the readings
need it at import: it loads in about 10 ms, the lexicon in one to two seconds.
"""

from __future__ import annotations

import functools
import re
from dataclasses import dataclass, fields
from pathlib import Path

import yaml

from ecqa.config import StrictLoader
from ecqa.lexicon.kinds import LexiconError

FUNCTION_WORDS_PATH = Path(__file__).with_name("function_words.yaml")
_WORD = re.compile(r"[a-z][a-z']*")


@dataclass(frozen=True)
class FunctionWords:
    """Each kind a tuple in the file's order (the order the generator picks from)."""

    articles: tuple[str, ...]
    owners: tuple[str, ...]
    possessives: tuple[str, ...]
    demonstratives: tuple[str, ...]
    quantifiers: tuple[str, ...]
    pronouns: tuple[str, ...]
    place_adverbs: tuple[str, ...]
    prepositions: tuple[str, ...]
    conjunctions: tuple[str, ...]
    auxiliaries: tuple[str, ...]
    modals: tuple[str, ...]
    question_words: tuple[str, ...]
    ordinals: tuple[str, ...]
    positions: tuple[str, ...]
    storey_words: tuple[str, ...]
    bare_storeys: tuple[str, ...]

    @functools.cached_property
    def determiners(self) -> frozenset[str]:
        """What opens a noun phrase: the articles, owners, possessives and demonstratives, and
        "some", the one quantifier that stands as an article ("some books on the shelf")."""
        return frozenset({*self.articles, *self.owners, *self.possessives, *self.demonstratives, "some"})

    @functools.cached_property
    def singling_out_nothing(self) -> frozenset[str]:
        """The words that single nothing out (rules 4 and 5 drop them from names and qualifiers):
        every kind but the ordinals, positions and storey words (they single out: "the second
        shelf", "the top floor"), less the words that are also things or states ("can")."""
        kept = ("ordinals", "positions", "storey_words", "bare_storeys")
        return frozenset(w for f in fields(self) if f.name not in kept for w in getattr(self, f.name)) - {"can"}

    @functools.cached_property
    def storey(self) -> frozenset[str]:
        """The words that tell one storey from another before "floor": "the second floor", "the top floor"."""
        return frozenset({*self.ordinals, *self.positions, *self.storey_words})

    @functools.cached_property
    def verbs(self) -> frozenset[str]:
        """The auxiliaries and modals: the verbs a question asks with ("what colour is", "what colour did we paint")."""
        return frozenset({*self.auxiliaries, *self.modals})


def parse_function_words(doc, where: str = FUNCTION_WORDS_PATH.name) -> FunctionWords:
    """``doc`` (the YAML's mapping) checked: every kind of :class:`FunctionWords` and no other,
    each a non-empty list of distinct lowercase words. Raises LexiconError naming the kind."""
    kinds = [f.name for f in fields(FunctionWords)]
    if not isinstance(doc, dict):
        raise LexiconError(f"{where}: expected a mapping of kinds to words, got {type(doc).__name__}")
    if missing := [k for k in kinds if k not in doc]:
        raise LexiconError(f"{where}: missing kind(s) {missing}")
    if unknown := sorted(set(doc) - set(kinds)):
        raise LexiconError(f"{where}: unknown kind(s) {unknown}; kinds: {kinds}")
    out = {}
    for kind in kinds:
        words = doc[kind]
        if not isinstance(words, list) or not words:
            raise LexiconError(f"{where}: {kind}: expected a non-empty list of words, got {words!r}")
        for w in words:
            if not isinstance(w, str) or not _WORD.fullmatch(w):
                raise LexiconError(f"{where}: {kind}: {w!r} is not one lowercase word")
        if len(set(words)) != len(words):
            raise LexiconError(f"{where}: {kind}: {sorted({w for w in words if words.count(w) > 1})} listed twice")
        out[kind] = tuple(words)
    return FunctionWords(**out)


@functools.cache
def load_function_words(path: str | Path = FUNCTION_WORDS_PATH) -> FunctionWords:
    """The function words of ``path`` (the package's file by default), checked."""
    with open(path, encoding="utf-8") as f:
        try:
            doc = yaml.load(f, Loader=StrictLoader)  # noqa: S506 - a SafeLoader subclass
        except yaml.YAMLError as e:
            raise LexiconError(f"{Path(path).name}: {e}") from None
    return parse_function_words(doc, Path(path).name)
